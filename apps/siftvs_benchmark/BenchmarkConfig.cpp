#include "BenchmarkConfig.h"

#include <filesystem>

#include <siftvs/experiments/RunSummary.h>

#include <siftvs/Exception.h>

namespace siftvs::benchmark
{

// canonical names
std::vector<std::string> methodNames(const BenchmarkConfig &config)
{
  std::vector<std::string> names;
  for (const control::Method &m : config.methods) {
    names.push_back(m.name());
  }
  return names;
}


// what decides the results
nlohmann::json protocolJson(const BenchmarkConfig &c)
{
  nlohmann::json protocol = experiments::settingsJson(c.servo, c.controller, c.loop);
  protocol.update({{"methods", methodNames(c)},
                   {"observer", nameOf(c.observer)},
                   {"ideal_keypoints", c.idealKeypoints},
                   {"starts", c.startsFile.empty() ? c.starts : 0},
                   {"starts_file", c.startsFile},
                   {"seed", c.seed},
                   {"sampler", nameOf(c.sampler)},
                   {"translation_mm", c.ranges.translationMm},
                   {"tilt_deg", c.ranges.tiltDeg},
                   {"roll_deg", c.sampler == Sampler::LookAt       ? c.lookAt.rollDeg
                                : c.sampler == Sampler::Hemisphere ? c.hemisphere.rollDeg
                                                                   : c.ranges.rollDeg},
                   {"look_at",
                    {{"box_m", {c.lookAt.boxXM, c.lookAt.boxYM, c.lookAt.boxZM}},
                     {"circles", c.lookAt.circles},
                     {"circle_step_m", c.lookAt.circleStepM}}},
                   {"hemisphere",
                    {{"off_axis_deg", {c.hemisphere.offAxisMinDeg, c.hemisphere.offAxisMaxDeg}},
                     {"distance_m", {c.hemisphere.distanceMinM, c.hemisphere.distanceMaxM}},
                     {"circles", c.hemisphere.circles},
                     {"circle_step_m", c.hemisphere.circleStepM}}},
                   {"key_views", c.keyViews},
                   {"key_view_depth", nameOf(c.keyViewDepth)},
                   {"hand_over",
                    {{"near_translation_m", c.handOver.nearTranslation},
                     {"near_rotation_rad", c.handOver.nearRotation},
                     {"min_matches", c.handOver.minMatches},
                     {"blend_iterations", c.handOver.blendIterations}}},
                   {"max_redraws", c.maxRedraws},
                   {"shard", std::to_string(c.shardIndex) + "/" + std::to_string(c.shardCount)}});
  return protocol;
}


// shards of one benchmark differ only there
nlohmann::json withoutShard(nlohmann::json protocol)
{
  protocol.erase("shard");
  return protocol;
}


// combinations that cannot give a meaningful result
void validate(const BenchmarkConfig &c)
{
  const auto reject = [](const std::string &why) { throw Exception(Exception::Code::InvalidArgument, why); };
  if (c.methods.empty()) {
    reject("--methods: no method");
  }
  if (c.controller.dof == 4 && c.sampler != Sampler::Uniform && c.startsFile.empty()) {
    reject("--sampler " + nameOf(c.sampler) + " tilts the camera towards its look-at point: it needs --dof 6");
  }
  if (c.controller.dof == 4 && c.sampler == Sampler::Uniform && c.ranges.tiltDeg != 0.0 && c.startsFile.empty()) {
    reject("--tilt-deg must be 0 with --dof 4: a 4DOF servo cannot correct rotations about x and y");
  }
  if (c.sampler == Sampler::Hemisphere) {
    (void)HemisphereSampler(c.hemisphere, c.seed); // its ranges, before anything is written
  }
  if (c.keyViews.rfind("rings:", 0) == 0) {
    (void)experiments::parseRingViews(c.keyViews);
  }
  else if (!c.keyViews.empty() && !std::filesystem::is_directory(c.keyViews)) {
    reject("--key-views: '" + c.keyViews + "' is neither rings:E1,E2,...:N nor a directory holding a saved memory");
  }
  for (const control::Method &m : c.methods) {
    if (m.servoesOnImage() && (c.observer == ObserverKind::Ideal || !c.keyViews.empty())) {
      reject(m.name() + " servoes on the rendered image: it takes neither --observer ideal nor --key-views");
    }
  }
  if (!c.keyViews.empty() && c.observer == ObserverKind::Ideal) {
    reject("--key-views servoes through rendered key views: it needs the rendered observer");
  }
  if (c.shardCount < 1 || c.shardIndex < 1 || c.shardIndex > c.shardCount) {
    reject("--shard i/N needs 1 <= i <= N");
  }
  if (c.jobs < 1) {
    reject("--jobs must be >= 1");
  }
  if (c.startsFile.empty() && c.starts == 0) {
    reject("--starts must be >= 1");
  }
  if (c.out.empty()) {
    reject("--out is required");
  }
}

} // namespace siftvs::benchmark
