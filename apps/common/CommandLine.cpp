#include "CommandLine.h"

#include <siftvs/sim/PoseDisplacement.h>

#include "Numeric.h"

namespace siftvs::apps
{

// where the scene and the reference come from
void addSceneOptions(CLI::App &app, experiments::SimulatedServoSpec &spec, DeferredOptions &deferred)
{
  app.add_option("--scene", spec.scene.scene,
                 "katana | free | objects | poster | tabletop | tabletop_b | sparse | FILE.xml")
      ->required();
  app.add_option("--texture", spec.scene.texture, "replacement target texture (PNG or JPEG)")->check(CLI::ExistingFile);
  app.add_option("--width", spec.scene.render.width, "image width, px")->check(between(64, 4096));
  app.add_option("--height", spec.scene.render.height, "image height, px")->check(between(48, 4096));
  app.add_option("--camera", spec.scene.camera, "servo camera (default: eye_in_hand, else free_camera)");
  app.add_option("--reference", deferred.reference,
                 "move the reference pose from the scene's: \"dx dy dz rx ry rz\" (mm, deg), e.g. to put the "
                 "target off-centre as in the paper's Figure 2");
}


// the servoed axes and the gains
void addControllerOptions(CLI::App &app, control::ControllerConfig &config)
{
  app.add_flag("--robust", config.robust,
               "SIFT-moment schemes: drop correspondences that disagree with the set's consensus (trimmed means)");
  app.add_option("--depth", config.depth,
                 "depth in the SIFT-moment interaction matrices: desired (Z*), scale (a constant from the SIFT scale "
                 "ratios) or plane (a plane fitted to them)")
      ->transform(choices<DepthMode>());
  app.add_option("--depth-feature", config.depthFeature,
                 "SIFT-moment schemes' depth feature: spread (the default: log rms distance of the keypoints to their "
                 "centroid), scale (the paper's mean SIFT scale) or log-scale (mean log scale)")
      ->transform(choices<ScaleMode>());
  app.add_option("--final-stage", config.finalStage,
                 "SIFT-moment schemes near the goal: none (the paper's method) or points (point IBVS over every "
                 "correspondence once their median distance to the desired positions is below --final-stage-error)")
      ->transform(choices<control::FinalStage>());
  app.add_option("--final-stage-error", config.finalStageError,
                 "the hand-over distance of --final-stage points, normalized image coordinates (0.01: 5 px at "
                 "f = 500 px)")
      ->check(above(0.0));
  app.add_option("--dof", config.dof, "4 (vx, vy, vz, wz) or 6")->required()->check(oneOf({4, 6}));
  app.add_option("--gain", config.gain, "lambda in 1/s (default 7.5: 0.3 per 40 ms period; photometric runs ViSP's 30)")
      ->check(above(0.0));
  app.add_option("--feature-gains", config.featureGains,
                 "relative gain of each feature row, e.g. \"1 1 0.33 1\" for a slower depth (the paper's K)")
      ->delimiter(' ');
}


// how long and how fast the loop runs, and when it counts as settled
void addLoopOptions(CLI::App &app, control::LoopOptions &options, DeferredOptions &deferred)
{
  app.add_option("--max-iterations", options.maxIterations, "iteration limit")->check(between(1, 100000));
  app.add_option("--period", options.period, "control period, s")->check(between(0.002, 1.0));
  app.add_option("--settle-mm", deferred.settleMm,
                 "settled when |v|/gain, the estimated remaining motion, stays below this (mm) ...")
      ->check(atLeast(0.0));
  app.add_option("--settle-deg", deferred.settleDeg, "... and this (deg), averaged over 5 iterations")
      ->check(atLeast(0.0));
}


// the perception options, shared with siftvs_live
void addPerceptionOptions(CLI::App &app, experiments::SimulatedServoSpec &spec)
{
  addPerceptionOptions(app, spec.sift, spec.match);
}


// the perturbations, each off by default
void addPerturbationOptions(CLI::App &app, experiments::Perturbations &p, DeferredOptions &deferred)
{
  app.add_option("--image-noise", p.imageNoise, "Gaussian image noise, std in grey levels")->check(between(0.0, 128.0));
  app.add_option("--blur", p.blur, "Gaussian blur of every image, std in px")->check(between(0.0, 20.0));
  app.add_option("--distortion", p.distortion, "radial lens distortion k1 of the rendering (normalized units)")
      ->check(between(-1.0, 1.0));
  app.add_option("--occluder", p.occluder, "a dark bar sweeping across the current images, fraction of the width")
      ->check(between(0.0, 0.99));
  app.add_option("--light-intensity", p.lightIntensity, "light of the current frames, times the reference's")
      ->check(between(0.05, 10.0));
  app.add_option("--light-azimuth", p.lightAzimuthDeg, "light direction of the current frames turned by DEG")
      ->check(between(-360.0, 360.0));
  app.add_option("--intrinsics-error", deferred.intrinsicsErrorPct,
                 "focal lengths and principal point given to the controller off by PCT %")
      ->check(between(-50.0, 200.0));
  app.add_option("--depth-error", deferred.depthErrorPct, "Z* given to the controller off by PCT %")
      ->check(between(-80.0, 400.0));
  app.add_option("--hand-eye", deferred.handEye,
                 "the Katana's belief of its camera mount off by \"dx dy dz rx ry rz\" (mm, deg, camera frame)");
  app.add_option("--wrong-matches", p.wrongMatches, "fraction of verified correspondences made wrong")
      ->check(between(0.0, 0.95));
  app.add_option("--perturbation", p.texture,
                 "the target's texture for the current frames, drawn anew per start from the clean one: vitvs "
                 "(ViT-VS: random erasing, brightness, contrast, static noise) or one part alone: erase | "
                 "brightness-contrast | static-noise")
      ->transform(choices<experiments::TexturePerturbation>());
  app.add_option("--perturbation-seed", p.seed, "seed of the image noise, the wrong matches and the texture");
}


// displacements are parsed by siftvs, which names the problem; mm and deg to m and rad
void applyDeferred(const DeferredOptions &deferred, experiments::SimulatedServoSpec &spec, control::LoopOptions &loop)
{
  spec.perturbations.intrinsicsError = 1e-2 * deferred.intrinsicsErrorPct;
  spec.perturbations.depthError = 1e-2 * deferred.depthErrorPct;
  spec.perturbations.handEye = sim::parseDisplacement(deferred.handEye);
  spec.reference = sim::parseDisplacement(deferred.reference);
  loop.settle.translation = 1e-3 * deferred.settleMm;
  loop.settle.rotation = detail::radians(deferred.settleDeg);
}

} // namespace siftvs::apps
