// Controllers, the Observer and Robot interfaces (subclassable in Python: a user's camera and arm), the
// library's ServoLoop with listeners, and MomentServo; twists as numpy 6-vectors.
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <visp3/core/vpExponentialMap.h>

#include <siftvs/EnumNames.h>
#include <siftvs/Exception.h>
#include <siftvs/MomentServo.h>
#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/IterationRecord.h>
#include <siftvs/control/ServoLoop.h>

#include "Arrays.h"
#include "Bindings.h"
#include "Errors.h"

namespace siftvs::python
{
namespace
{

using control::Observer;
using control::Robot;
using control::RobotStatus;
using control::RobotStop;
using control::TwistController;

// an Observer written in Python: observe() returns (current, desired), observe_image() an H x W uint8 image
class PyObserver : public Observer
{
public:
  void observe(Correspondences &out) override
  {
    py::gil_scoped_acquire gil;
    const py::function f = py::get_override(static_cast<const Observer *>(this), "observe");
    if (!f) {
      throw Exception(Exception::Code::NotInitialized, "siftvs.Observer: observe() is not overridden");
    }
    try {
      const py::tuple pair = f();
      if (pair.size() != 2) {
        throw Exception(Exception::Code::InvalidArgument, "siftvs.Observer.observe() must return (current, desired)");
      }
      fromArrays(pair[0], pair[1], out);
    }
    catch (const py::error_already_set &e) {
      rethrowInCpp(e);
    }
    catch (const py::cast_error &) {
      throw Exception(Exception::Code::InvalidArgument, "siftvs.Observer.observe() must return (current, desired)");
    }
    m_stats = control::ObservationStats{};
    m_stats.inliers = out.size();
  }

  void observeImage(vpImage<unsigned char> &out) override
  {
    py::gil_scoped_acquire gil;
    const py::function f = py::get_override(static_cast<const Observer *>(this), "observe_image");
    if (!f) {
      Observer::observeImage(out); // the base class's refusal: an observer of correspondences only
    }
    try {
      const py::array image = f();
      const cv::Mat view = greyView(image, "siftvs.Observer.observe_image()");
      out.resize(static_cast<unsigned int>(view.rows), static_cast<unsigned int>(view.cols));
      std::copy(view.data, view.data + view.total(), out.bitmap);
    }
    catch (const py::error_already_set &e) {
      rethrowInCpp(e);
    }
    m_stats = control::ObservationStats{};
  }

  const control::ObservationStats &lastStats() const override { return m_stats; }

private:
  control::ObservationStats m_stats;
};


// a Robot written in Python: apply_twist(twist, period) returns None (done) or a message (it stopped)
class PyRobot : public Robot
{
public:
  RobotStatus applyTwist(const vpColVector &v_c, double period) override
  {
    py::gil_scoped_acquire gil;
    try {
      return statusOf(call("apply_twist", fromVector(v_c), period));
    }
    catch (const py::error_already_set &e) { // the arm's own failure: the loop stops it as a fault
      return {RobotStop::Fault, e.what()};
    }
  }

  vpHomogeneousMatrix pose() const override
  {
    py::gil_scoped_acquire gil;
    try {
      return toPose(call("pose"), "siftvs.Robot.pose()");
    }
    catch (const py::error_already_set &e) {
      rethrowInCpp(e);
    }
  }

  RobotStatus moveTo(const vpHomogeneousMatrix &wMc) override
  {
    py::gil_scoped_acquire gil;
    try {
      return statusOf(call("move_to", fromPose(wMc)));
    }
    catch (const py::error_already_set &e) {
      return {RobotStop::Fault, e.what()};
    }
  }

  void stop() override
  {
    py::gil_scoped_acquire gil;
    const py::function f = py::get_override(static_cast<const Robot *>(this), "stop");
    if (f) { // optional: a robot that moves only when told needs no stop
      try {
        f();
      }
      catch (const py::error_already_set &e) {
        rethrowInCpp(e);
      }
    }
  }

private:
  // the override's result; a missing override or a Python error as a fault
  template <typename... Args>
  py::object call(const char *name, Args &&...args) const
  {
    const py::function f = py::get_override(static_cast<const Robot *>(this), name);
    if (!f) {
      throw Exception(Exception::Code::NotInitialized, std::string("siftvs.Robot: ") + name + "() is not overridden");
    }
    return f(std::forward<Args>(args)...);
  }

  // None: done; a string: the robot stopped, and why
  static RobotStatus statusOf(const py::object &result)
  {
    if (result.is_none()) {
      return {};
    }
    return {RobotStop::Fault, py::str(result)};
  }
};


// a Python callable as a LoopListener: one dict per iteration
class PyListener : public control::LoopListener
{
public:
  explicit PyListener(py::function f) : m_f(std::move(f)) {}
  ~PyListener() override
  {
    py::gil_scoped_acquire gil; // the function is a Python object
    m_f = py::function();
  }

  void onIteration(const control::IterationRecord &r) override
  {
    py::gil_scoped_acquire gil;
    py::dict d;
    d["iteration"] = r.iteration;
    d["time"] = r.time;
    d["observed"] = r.observed;
    d["commanded"] = r.commanded;
    d["inliers"] = r.observation.inliers;
    vpColVector twist(6);
    for (unsigned int i = 0; i < 6; ++i) {
      twist[i] = r.twist[i];
    }
    d["twist"] = fromVector(twist);
    d["error"] = r.error != nullptr ? py::object(fromVector(*r.error)) : py::none();
    if (r.hasGroundTruth) {
      d["truth_translation"] = py::make_tuple(r.translation[0], r.translation[1], r.translation[2]);
    }
    m_f(d);
  }

private:
  py::function m_f;
};


// the same correspondences every time, in C++: the baseline of the Python loop's overhead (bench_python_loop.py)
class FixedObserver : public Observer
{
public:
  explicit FixedObserver(Correspondences c) : m_c(std::move(c)) { m_stats.inliers = m_c.size(); }
  void observe(Correspondences &out) override { out = m_c; }
  const control::ObservationStats &lastStats() const override { return m_stats; }

private:
  Correspondences m_c;
  control::ObservationStats m_stats;
};


// a robot that takes every twist and does not move, in C++: the same baseline
class StillRobot : public Robot
{
public:
  RobotStatus applyTwist(const vpColVector &, double) override { return {}; }
  vpHomogeneousMatrix pose() const override { return vpHomogeneousMatrix(); }
  RobotStatus moveTo(const vpHomogeneousMatrix &) override { return {}; }
  void stop() override {}
};


// the loop with what it refers to kept by Python (keep_alive) and its listeners owned here
struct LoopHolder
{
  std::unique_ptr<control::ServoLoop> loop;
  std::vector<std::unique_ptr<PyListener>> listeners;
};


// Method names -> a controller, with Z* and the options a user sets first
std::unique_ptr<TwistController> makeController(const std::string &method, int dof, double desiredDepth,
                                                std::optional<double> gain, bool robust,
                                                const std::optional<std::string> &depthFeature,
                                                const std::optional<std::string> &finalStage,
                                                std::optional<double> finalStageError)
{
  control::ControllerConfig config;
  config.method = control::Method::parse(method);
  config.dof = dof;
  config.desiredDepth = desiredDepth;
  config.robust = robust;
  if (depthFeature) {
    config.depthFeature = parseName<ScaleMode>(*depthFeature);
  }
  if (finalStage) {
    config.finalStage = parseName<control::FinalStage>(*finalStage);
  }
  if (finalStageError) {
    config.finalStageError = *finalStageError;
  }
  config = control::configFor(config.method, config);
  if (gain) {
    config.gain = *gain;
  }
  return control::makeController(config);
}


// "decoupled"/"coupled" and 4/6 as MomentServo's scheme
Scheme schemeOf(const std::string &name, int dof)
{
  if ((name != "decoupled" && name != "coupled") || (dof != 4 && dof != 6)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "MomentServo: scheme must be 'decoupled' or 'coupled' and dof 4 or 6, got '" + name + "', " +
                        std::to_string(dof));
  }
  return name == "decoupled" ? (dof == 4 ? Scheme::Decoupled4Dof : Scheme::Decoupled6Dof)
                             : (dof == 4 ? Scheme::Coupled4Dof : Scheme::Coupled6Dof);
}

} // namespace


void bindControl(py::module_ &m)
{
  py::list methods;
  for (const control::Method &method : control::Method::all()) {
    methods.append(method.name());
  }
  m.attr("METHODS") = py::tuple(methods);

  py::class_<TwistController>(m, "Controller", R"doc(
A controller: correspondences (or, for 'photometric', the image) in, a camera twist out. Made by
make_controller(). compute(current, desired) takes two N x 4 arrays (x, y, scale, angle) and returns the
twist (v_x, v_y, v_z, w_x, w_y, w_z) in the current camera frame, m/s and rad/s.)doc")
      .def(
          "compute",
          [](TwistController &c, const py::array &current, const py::array &desired) {
            Correspondences k;
            fromArrays(current, desired, k);
            return fromVector(c.computeControlLaw(k));
          },
          py::arg("current"), py::arg("desired"))
      .def_property_readonly(
          "error", [](const TwistController &c) { return fromVector(c.error()); }, "e = s - s* of the last compute()")
      .def_property_readonly("feature_names", &TwistController::featureNames)
      .def_property_readonly("gain", &TwistController::gain, "lambda, 1/s")
      .def_property_readonly("servoes_on_image", &TwistController::servoesOnImage);

  m.def("make_controller", &makeController, py::arg("method"), py::kw_only(), py::arg("dof"), py::arg("desired_depth"),
        py::arg("gain") = py::none(), py::arg("robust") = false, py::arg("depth_feature") = py::none(),
        py::arg("final_stage") = py::none(), py::arg("final_stage_error") = py::none(), R"doc(
The controller of a method (one of siftvs.METHODS: 'decoupled:full', 'decoupled:one-to-one', 'coupled:full',
'coupled:one-to-one', 'points', 'moments'), dof 4 (v_x, v_y, v_z, w_z) or 6, desired_depth Z* in m (the
target's depth at the reference pose); gain lambda in 1/s (default: the method's); robust: trimmed means;
depth_feature 'spread' (default), 'scale' or 'log-scale'; final_stage 'none' (default) or 'points' (point
IBVS once the correspondences' median distance to their desired positions, normalized image coordinates, is
below final_stage_error, default 0.01). The ViSP baselines take ViSP's settings.)doc");

  py::class_<MomentServo>(m, "MomentServo", R"doc(
The paper's features and control law in one object (C++ siftvs::MomentServo): scheme 'decoupled' or
'coupled', dof 4 or 6. compute_control_law(current, desired) returns the twist.)doc")
      .def(py::init([](const std::string &scheme, int dof) { return MomentServo(schemeOf(scheme, dof)); }),
           py::arg("scheme") = "decoupled", py::arg("dof") = 6)
      .def("set_desired_depth", &MomentServo::setDesiredDepth, py::arg("z_star"), "Z*, m")
      .def("set_lambda", &MomentServo::setLambda, py::arg("gain"), "lambda, 1/s")
      .def(
          "compute_control_law",
          [](MomentServo &s, const py::array &current, const py::array &desired) {
            Correspondences k;
            fromArrays(current, desired, k);
            return fromVector(s.computeControlLaw(k));
          },
          py::arg("current"), py::arg("desired"))
      .def_property_readonly("error", [](const MomentServo &s) { return fromVector(s.error()); });

  py::class_<Observer, PyObserver>(m, "Observer", R"doc(
A camera for ServoLoop. Subclass it: observe(self) returns (current, desired), two N x 4 arrays of the
correspondences between the current view and the reference; raise siftvs.Error with kind 'too few
correspondences' when the view gives too few (the loop then stops the robot as 'too few matches').
observe_image(self), for the photometric method, returns the current H x W uint8 grey image.)doc")
      .def(py::init<>())
      .def(
          "observe",
          [](Observer &o) {
            Correspondences c;
            {
              py::gil_scoped_release released; // a C++ observer renders and matches; a Python one takes it back
              o.observe(c);
            }
            return toArrays(c);
          },
          "This view's correspondences: (current, desired), two N x 4 arrays.");

  py::class_<Robot, PyRobot>(m, "Robot", R"doc(
An arm carrying the camera, for ServoLoop. Subclass it: apply_twist(self, twist, period) moves the camera
with the twist (v_x, v_y, v_z, w_x, w_y, w_z; current camera frame; m/s, rad/s) for period s and returns
None, or a message when it stopped; pose(self) returns wMc, 4 x 4 (m); move_to(self, wMc) puts it there
(None or a message); stop(self), optional, holds it still.)doc")
      .def(py::init<>())
      .def(
          "apply_twist",
          [](Robot &r, const py::array &twist, double period) -> py::object {
            const RobotStatus status = r.applyTwist(toTwist(twist, "twist"), period);
            return status.ok() ? py::object(py::none()) : py::object(py::str(status.message));
          },
          py::arg("twist"), py::arg("period"), "Moves the camera; None, or why the robot stopped.")
      .def(
          "pose", [](const Robot &r) { return fromPose(r.pose()); }, "wMc, 4 x 4, m.")
      .def(
          "move_to",
          [](Robot &r, const py::array &wMc) -> py::object {
            const RobotStatus status = r.moveTo(toPose(wMc, "wMc"));
            return status.ok() ? py::object(py::none()) : py::object(py::str(status.message));
          },
          py::arg("wMc"), "Puts the camera at wMc; None, or why it cannot.")
      .def("stop", &Robot::stop, "Holds the robot still.");

  py::class_<control::LoopOutcome>(m, "LoopOutcome", "Why a run ended: reason, iterations, message.")
      .def_property_readonly("reason", [](const control::LoopOutcome &o) { return control::toString(o.reason); })
      .def_readonly("iterations", &control::LoopOutcome::iterations)
      .def_readonly("message", &control::LoopOutcome::message)
      .def_property_readonly("settled",
                             [](const control::LoopOutcome &o) { return o.reason == control::StopReason::Settled; })
      .def("__repr__", [](const control::LoopOutcome &o) {
        return "<LoopOutcome " + control::toString(o.reason) + " after " + std::to_string(o.iterations) +
               " iterations: " + o.message + ">";
      });

  py::class_<LoopHolder>(m, "ServoLoop", R"doc(
The library's loop: observer -> controller -> robot each period until the servo settles (the commanded
motion below settle_mm and settle_deg over five iterations), max_iterations, or a failure of perception,
controller or robot; whatever ends it, the robot is stopped. run() releases the GIL (a Python observer or
robot takes it back for its own calls) and returns a LoopOutcome.)doc")
      .def(py::init([](Observer &observer, TwistController &controller, Robot &robot, int maxIterations, double period,
                       double settleMm, double settleDeg) {
             control::LoopOptions options;
             options.maxIterations = maxIterations;
             options.period = period;
             options.settle.translation = 1e-3 * settleMm;
             options.settle.rotation = settleDeg * 3.14159265358979323846 / 180.0;
             auto holder = std::make_unique<LoopHolder>();
             holder->loop = std::make_unique<control::ServoLoop>(observer, controller, robot, options);
             return holder;
           }),
           py::arg("observer"), py::arg("controller"), py::arg("robot"), py::kw_only(),
           py::arg("max_iterations") = control::LoopOptions().maxIterations,
           py::arg("period") = control::LoopOptions().period, py::arg("settle_mm") = 0.1, py::arg("settle_deg") = 0.1,
           py::keep_alive<1, 2>(), py::keep_alive<1, 3>(), py::keep_alive<1, 4>())
      .def(
          "add_listener",
          [](LoopHolder &h, py::function f) {
            h.listeners.push_back(std::make_unique<PyListener>(std::move(f)));
            h.loop->addListener(*h.listeners.back());
          },
          py::arg("function"), "Calls function(record) after every iteration; record is a dict.")
      .def(
          "set_ground_truth",
          [](LoopHolder &h, py::function f) {
            h.loop->setGroundTruth([f] {
              py::gil_scoped_acquire gil;
              return toPose(f(), "ground truth");
            });
          },
          py::arg("function"),
          "function() returns cdMc (4 x 4), recorded in each record's truth_translation; the loop never reads it.")
      .def(
          "run", [](LoopHolder &h) { return h.loop->run(); }, py::call_guard<py::gil_scoped_release>());

  py::class_<FixedObserver, Observer>(m, "_FixedObserver", "C++: the same correspondences every time (benchmarks).")
      .def(py::init([](const py::array &current, const py::array &desired) {
        Correspondences c;
        fromArrays(current, desired, c);
        return std::make_unique<FixedObserver>(std::move(c));
      }));
  py::class_<StillRobot, Robot>(m, "_StillRobot", "C++: takes every twist, never moves (benchmarks).")
      .def(py::init<>());

  m.def(
      "integrate_twist",
      [](const py::array &wMc, const py::array &twist, double period) {
        if (!(std::isfinite(period) && period >= 0.0)) {
          throw Exception(Exception::Code::InvalidArgument, "integrate_twist: period must be a finite number >= 0 s");
        }
        return fromPose(toPose(wMc, "wMc") * vpExponentialMap::direct(toTwist(twist, "twist"), period));
      },
      py::arg("wMc"), py::arg("twist"), py::arg("period"),
      "wMc moved by a camera-frame twist held for period s (ViSP's exponential map): for a Python robot.");
}

} // namespace siftvs::python
