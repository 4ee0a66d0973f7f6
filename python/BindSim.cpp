// siftvs.sim: a MuJoCo scene set up for servoing (its camera, reference view, robot and rendered SIFT
// observer), rendering a pose to numpy, the benchmark's start samplers and the ViT-VS texture perturbation.
#include <memory>
#include <string>

#include <pybind11/stl.h>

#include <opencv2/core.hpp>

#include <siftvs/EnumNames.h>
#include <siftvs/Exception.h>
#include <siftvs/control/ControllerFactory.h>
#include <siftvs/experiments/SimulatedServo.h>
#include <siftvs/experiments/TexturePerturbation.h>
#include <siftvs/sim/PoseDisplacement.h>

#include "Arrays.h"
#include "Bindings.h"
#include "StartGenerator.h"

namespace siftvs::python
{
namespace
{

using experiments::SimulatedServo;

// six numbers (mm, deg) as a displacement
sim::Displacement displacementOf(const py::array &a)
{
  const vpColVector v = toTwist(a, "start (dx dy dz mm, rx ry rz deg)");
  return sim::Displacement{v[0], v[1], v[2], v[3], v[4], v[5]};
}


// count starts of a sampler, each redrawn until the scene's robot reaches it (as siftvs_benchmark does)
template <typename Sampler>
py::array_t<double> startsOf(SimulatedServo &s, const Sampler &sampler, std::size_t count)
{
  const vpHomogeneousMatrix cdMo = s.referencePose().inverse() * s.scene().target().wMo;
  py::array_t<double> out({static_cast<py::ssize_t>(count), py::ssize_t{6}});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < count; ++i) {
    bool found = false;
    for (unsigned int attempt = 0; attempt <= 200 && !found; ++attempt) {
      const std::optional<sim::Displacement> d = sampler.draw(i, attempt, cdMo);
      if (d && s.moveToStart(*d)) {
        const double values[6] = {d->dx_mm, d->dy_mm, d->dz_mm, d->rx_deg, d->ry_deg, d->rz_deg};
        for (int k = 0; k < 6; ++k) {
          o(static_cast<py::ssize_t>(i), k) = values[k];
        }
        found = true;
      }
    }
    if (!found) {
      throw Exception(Exception::Code::InvalidArgument,
                      "no reachable start " + std::to_string(i) + " in 201 draws: the ranges miss the robot's reach");
    }
  }
  s.moveToStart(sim::Displacement{});
  return out;
}

} // namespace


void bindSim(py::module_ &parent)
{
  py::module_ m = parent.def_submodule("sim", "The MuJoCo simulator: scenes, rendering, starts, perturbations.");

  py::class_<SimulatedServo>(m, "Simulation", R"doc(
A shipped scene ('poster', 'free', 'katana', 'objects', 'tabletop', 'tabletop_b', 'sparse') or an MJCF file,
rendered width x height, set up for servoing: the robot at the reference pose, its image and SIFT reference
taken. observer (the rendered camera matched with SIFT) and robot (the free camera or the Katana) plug into
siftvs.ServoLoop; render(wMc) gives the grey image seen from a pose. Render from the thread that made it.)doc")
      .def(py::init([](const std::string &scene, int width, int height, const std::string &texture) {
             experiments::SimulatedServoSpec spec;
             spec.scene.scene = scene;
             spec.scene.texture = texture;
             spec.scene.render.width = width;
             spec.scene.render.height = height;
             return std::make_unique<SimulatedServo>(spec);
           }),
           py::arg("scene") = "poster", py::kw_only(), py::arg("width") = 640, py::arg("height") = 480,
           py::arg("texture") = "")
      .def_property_readonly("camera", &SimulatedServo::controllerIntrinsics, "The camera's intrinsics, px.")
      .def_property_readonly("desired_depth", &SimulatedServo::desiredDepth, "Z* of the reference pose, m.")
      .def_property_readonly(
          "reference_pose", [](const SimulatedServo &s) { return fromPose(s.referencePose()); },
          "wMc of the reference (desired) pose, 4 x 4, m.")
      .def_property_readonly(
          "reference_image", [](const SimulatedServo &s) { return toNumpy(*s.referenceImage()); },
          "The reference image, H x W uint8 (a copy).")
      .def_property_readonly(
          "observer", [](SimulatedServo &s) -> control::Observer & { return s.observer(); },
          py::return_value_policy::reference_internal, "The rendered camera, matched with SIFT (a siftvs.Observer).")
      .def_property_readonly(
          "robot", [](SimulatedServo &s) -> control::Robot & { return s.robot(); },
          py::return_value_policy::reference_internal, "The free camera or the Katana (a siftvs.Robot).")
      .def(
          "render",
          [](SimulatedServo &s, const py::array &wMc) {
            const vpHomogeneousMatrix pose = toPose(wMc, "wMc");
            const control::RobotStatus status = s.robot().moveTo(pose);
            if (!status.ok()) {
              throw Exception(Exception::Code::InvalidArgument,
                              "render: the camera cannot be put there: " + status.message);
            }
            vpImage<unsigned char> I;
            s.observer().observeImage(I);
            return toNumpy(I);
          },
          py::arg("wMc"), "The grey image from camera pose wMc (4 x 4, m); the robot is left there.")
      .def(
          "pose_of",
          [](const SimulatedServo &s, const py::array &start) {
            return fromPose(s.referencePose() * sim::displacementToPose(displacementOf(start)));
          },
          py::arg("start"), "wMc of a displacement from the reference pose (dx dy dz mm, rx ry rz deg).")
      .def(
          "move_to_start",
          [](SimulatedServo &s, const py::array &start) {
            std::string why;
            if (!s.moveToStart(displacementOf(start), &why)) {
              throw Exception(Exception::Code::InvalidArgument, "move_to_start: " + why);
            }
          },
          py::arg("start"), "Puts the robot at a displacement from the reference pose (mm, deg).")
      .def(
          "ground_truth", [](const SimulatedServo &s) { return fromPose(s.groundTruth()); },
          "cdMc: the camera in the reference camera frame, by the simulator (for scoring only).")
      .def(
          "make_controller",
          [](const SimulatedServo &s, const std::string &method, int dof, const std::string &finalStage) {
            control::ControllerConfig config;
            config.method = control::Method::parse(method);
            config.dof = dof;
            config.finalStage = parseName<control::FinalStage>(finalStage);
            return s.makeController(config);
          },
          py::arg("method"), py::kw_only(), py::arg("dof"), py::arg("final_stage") = "none",
          "The controller of a method with this scene's Z* (and, for 'photometric', its reference image and camera); "
          "final_stage 'points' for a scene with relief (a SIFT-moment scheme only).")
      .def(
          "look_at_starts",
          [](SimulatedServo &s, std::size_t count, std::uint64_t seed, std::array<double, 3> box, int circles,
             double circleStep, double rollDeg) {
            benchmark::LookAtRanges r;
            r.boxXM = box[0];
            r.boxYM = box[1];
            r.boxZM = box[2];
            r.circles = circles;
            r.circleStepM = circleStep;
            r.rollDeg = rollDeg;
            return startsOf(s, benchmark::LookAtSampler(r, seed), count);
          },
          py::arg("count"), py::kw_only(), py::arg("seed") = 1, py::arg("box_m") = std::array<double, 3>{1.2, 1.2, 0.3},
          py::arg("circles") = 4, py::arg("circle_step_m") = 0.08, py::arg("roll_deg") = 120.0,
          R"doc(count starts of ViT-VS's look-at protocol (siftvs_benchmark --sampler look-at, the same starts for
the same seed): a count x 6 array of displacements from the reference pose (dx dy dz mm, rx ry rz deg).)doc")
      .def(
          "hemisphere_starts",
          [](SimulatedServo &s, std::size_t count, std::uint64_t seed, std::array<double, 2> offAxis,
             std::array<double, 2> distance, double rollDeg) {
            benchmark::HemisphereRanges r;
            r.offAxisMinDeg = offAxis[0];
            r.offAxisMaxDeg = offAxis[1];
            r.distanceMinM = distance[0];
            r.distanceMaxM = distance[1];
            r.rollDeg = rollDeg;
            return startsOf(s, benchmark::HemisphereSampler(r, seed), count);
          },
          py::arg("count"), py::kw_only(), py::arg("seed") = 1,
          py::arg("off_axis_deg") = std::array<double, 2>{50.0, 80.0},
          py::arg("distance_m") = std::array<double, 2>{0.5, 0.8}, py::arg("roll_deg") = 180.0,
          "count starts of the hemisphere protocol (siftvs_benchmark --sampler hemisphere), count x 6.");

  m.def(
      "perturb_texture",
      [](const py::array &texture, const std::string &kind, std::uint64_t seed) {
        const cv::Mat clean = greyView(texture, "texture");
        cv::Mat out;
        experiments::perturbTexture(clean, parseName<experiments::TexturePerturbation>(kind), seed, out);
        vpImage<unsigned char> I(static_cast<unsigned int>(out.rows), static_cast<unsigned int>(out.cols));
        for (int r = 0; r < out.rows; ++r) {
          std::copy(out.ptr<unsigned char>(r), out.ptr<unsigned char>(r) + out.cols, I[static_cast<unsigned int>(r)]);
        }
        return toNumpy(I);
      },
      py::arg("texture"), py::arg("kind") = "vitvs", py::arg("seed") = 1,
      "A grey texture perturbed as ViT-VS does ('vitvs', or one part: 'erase', 'brightness-contrast', "
      "'static-noise'), the same for the same seed as siftvs_benchmark --perturbation.");
}

} // namespace siftvs::python
