#include <siftvs/sim/KatanaArm.h>

#include <siftvs/Exception.h>

#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpThetaUVector.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

#include "CameraModel.h"
#include "ErrorHandler.h"

namespace siftvs::sim
{
namespace
{

constexpr std::array<const char *, KatanaArm::kJoints> kJointNames = {
    "katana/motor1_pan", "katana/motor2_lift", "katana/motor3_lift", "katana/motor4_lift", "katana/motor5_wrist_roll"};
constexpr std::array<const char *, 2> kFingerJoints = {"katana/r_finger", "katana/l_finger"};
constexpr const char *kVelocityLimitNumeric = "katana/velocity_limit";
constexpr const char *kVelocitySuffix = "_velocity";
constexpr double kIkTolerance = 1e-10;

using Jacobian = Eigen::Matrix<double, 6, KatanaArm::kJoints, Eigen::RowMajor>;
using JointVector = Eigen::Matrix<double, KatanaArm::kJoints, 1>;

// Everything the physics loop of one control period reads and writes; trivially destructible so
// that the loop can run under guardMujoco().
struct ControlLoop
{
  const mjModel *m;
  mjData *d;
  int steps;
  double dt;
  const int *qposAdr;
  const int *positionActuator;
  const int *velocityActuator;
  const double *q0;
  const double *qdot;
  const double *lead;
  const int *compensatedDofs;
  int compensatedCount;
};

// mj_step1 -> servo targets and gravity compensation -> mj_step2, then mj_forward so that the
// kinematics (camera pose, Jacobian, rendering) match the final qpos.
void runControlLoop(const ControlLoop &c)
{
  for (int k = 0; k < c.steps; ++k) {
    mj_step1(c.m, c.d);
    // The reference is evaluated at the state's time, so perfect tracking means zero servo error.
    const double t = k * c.dt;
    for (int j = 0; j < KatanaArm::kJoints; ++j) {
      c.d->ctrl[c.positionActuator[j]] = c.q0[j] + c.qdot[j] * (t + c.lead[j]);
      if (c.velocityActuator[j] >= 0) {
        c.d->ctrl[c.velocityActuator[j]] = c.qdot[j];
      }
    }
    for (int i = 0; i < c.compensatedCount; ++i) {
      c.d->qfrc_applied[c.compensatedDofs[i]] = c.d->qfrc_bias[c.compensatedDofs[i]];
    }
    mj_step2(c.m, c.d);
  }
  mj_forward(c.m, c.d);
}

// Throws unless v is a finite vector of the given size.
void checkVector(const vpColVector &v, unsigned int size, const char *what)
{
  bool ok = v.size() == size;
  for (unsigned int i = 0; ok && i < size; ++i) {
    ok = std::isfinite(v[i]);
  }
  if (!ok) {
    throw Exception(Exception::Code::InvalidArgument, std::string("siftvs::sim::KatanaArm: ") + what + " must have " +
                                                          std::to_string(size) + " finite entries");
  }
}

} // namespace

// Looks every joint, actuator and limit up once.
KatanaArm::KatanaArm(Model &model, const KatanaOptions &options) : m_model(&model), m_options(options)
{
  const mjModel *m = model.model();
  m_cameraId = model.id(mjOBJ_CAMERA, options.cameraName);
  m_cameraBody = m->cam_bodyid[m_cameraId];
  const int numeric = model.findId(mjOBJ_NUMERIC, kVelocityLimitNumeric);
  for (int j = 0; j < kJoints; ++j) {
    const int joint = model.id(mjOBJ_JOINT, kJointNames[static_cast<std::size_t>(j)]);
    const auto js = static_cast<std::size_t>(j);
    m_qposAdr[js] = m->jnt_qposadr[joint];
    m_dofAdr[js] = m->jnt_dofadr[joint];
    m_positionActuator[js] = model.id(mjOBJ_ACTUATOR, kJointNames[js]);
    m_velocityActuator[js] = model.findId(mjOBJ_ACTUATOR, std::string(kJointNames[js]) + kVelocitySuffix);
    const bool limited = m->jnt_limited[joint] != 0;
    m_lower[js] = limited ? m->jnt_range[2 * joint] : -std::numeric_limits<double>::infinity();
    m_upper[js] = limited ? m->jnt_range[2 * joint + 1] : std::numeric_limits<double>::infinity();
    m_velocityLimit[js] = numeric >= 0 && m->numeric_size[numeric] == kJoints
                              ? m->numeric_data[m->numeric_adr[numeric] + j]
                              : std::numeric_limits<double>::infinity();
    const double kp = m->actuator_gainprm[mjNGAIN * m_positionActuator[js]];
    m_lead[js] = kp > 0.0 ? m->dof_damping[m_dofAdr[js]] / kp : 0.0;
    m_compensatedDofs.push_back(m_dofAdr[js]);
  }
  for (const char *finger : kFingerJoints) {
    const int joint = model.findId(mjOBJ_JOINT, finger);
    if (joint >= 0) {
      m_compensatedDofs.push_back(m->jnt_dofadr[joint]);
    }
  }
  m_scratch = makeData(m);
  m_jacp.resize(static_cast<std::size_t>(3) * m->nv);
  m_jacr.resize(static_cast<std::size_t>(3) * m->nv);
}

// Keyframe, then hold its configuration.
void KatanaArm::reset(const std::string &keyframe)
{
  m_model->resetToKeyframe(keyframe);
  holdCurrent();
}

// Explicit configuration, at rest.
void KatanaArm::reset(const vpColVector &q)
{
  checkVector(q, kJoints, "q");
  for (unsigned int j = 0; j < kJoints; ++j) {
    if (q[j] < m_lower[j] || q[j] > m_upper[j]) {
      throw Exception(Exception::Code::InvalidArgument,
                      "siftvs::sim::KatanaArm::reset: joint " + std::to_string(j + 1) + " outside its range");
    }
  }
  mjData *d = m_model->data();
  for (int j = 0; j < kJoints; ++j) {
    d->qpos[m_qposAdr[static_cast<std::size_t>(j)]] = q[static_cast<unsigned int>(j)];
  }
  for (int i = 0; i < m_model->model()->nv; ++i) {
    d->qvel[i] = 0.0;
  }
  holdCurrent();
}

// Position targets = current q, velocity targets = 0, forces cleared, kinematics updated.
void KatanaArm::holdCurrent()
{
  mjData *d = m_model->data();
  for (std::size_t j = 0; j < kJoints; ++j) {
    d->ctrl[m_positionActuator[j]] = d->qpos[m_qposAdr[j]];
    if (m_velocityActuator[j] >= 0) {
      d->ctrl[m_velocityActuator[j]] = 0.0;
    }
  }
  for (int dof : m_compensatedDofs) {
    d->qfrc_applied[dof] = 0.0;
  }
  m_model->forward();
}

// Reads qpos.
vpColVector KatanaArm::q() const
{
  vpColVector q(kJoints);
  for (std::size_t j = 0; j < kJoints; ++j) {
    q[static_cast<unsigned int>(j)] = m_model->data()->qpos[m_qposAdr[j]];
  }
  return q;
}

// Reads qvel.
vpColVector KatanaArm::qdot() const
{
  vpColVector v(kJoints);
  for (std::size_t j = 0; j < kJoints; ++j) {
    v[static_cast<unsigned int>(j)] = m_model->data()->qvel[m_dofAdr[j]];
  }
  return v;
}

// Camera pose of the live state.
vpHomogeneousMatrix KatanaArm::wMc() const { return cameraPose(*m_model->data(), m_cameraId); }

// The kinematics mj_jac and the camera pose need: positions, com-based dof frames, cameras.
void KatanaArm::setArmKinematics(mjData *d, const double *q) const
{
  const mjModel *m = m_model->model();
  const mjData *live = m_model->data();
  for (int i = 0; i < m->nq; ++i) {
    d->qpos[i] = live->qpos[i];
  }
  for (int i = 0; i < m->nmocap; ++i) {
    for (int k = 0; k < 3; ++k) {
      d->mocap_pos[3 * i + k] = live->mocap_pos[3 * i + k];
    }
    for (int k = 0; k < 4; ++k) {
      d->mocap_quat[4 * i + k] = live->mocap_quat[4 * i + k];
    }
  }
  for (std::size_t j = 0; j < kJoints; ++j) {
    d->qpos[m_qposAdr[j]] = q[j];
  }
  guardMujoco(Exception::Code::ModelError, "siftvs::sim::KatanaArm kinematics", [m, d] {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_camlight(m, d);
  });
}

// FK on the scratch data.
vpHomogeneousMatrix KatanaArm::forwardKinematics(const vpColVector &q) const
{
  checkVector(q, kJoints, "q");
  setArmKinematics(m_scratch.get(), q.data);
  return cameraPose(*m_scratch, m_cameraId);
}

// cJq = [R^T jacp; R^T jacr] restricted to the arm dofs, R = wRc (vision camera axes).
void KatanaArm::computeJacobian(const mjData *d) const
{
  const mjModel *m = m_model->model();
  mjtNum *jacp = m_jacp.data();
  mjtNum *jacr = m_jacr.data();
  const mjtNum *point = d->cam_xpos + 3 * m_cameraId;
  const int body = m_cameraBody;
  guardMujoco(Exception::Code::ModelError, "mj_jac",
              [m, d, jacp, jacr, point, body] { mj_jac(m, d, jacp, jacr, point, body); });
  const vpHomogeneousMatrix wMc = cameraPose(*d, m_cameraId);
  const int nv = m->nv;
  for (std::size_t j = 0; j < kJoints; ++j) {
    const int col = m_dofAdr[j];
    for (unsigned int r = 0; r < 3; ++r) {
      double lin = 0.0;
      double ang = 0.0;
      for (unsigned int k = 0; k < 3; ++k) {
        lin += wMc[k][r] * jacp[static_cast<int>(k) * nv + col];
        ang += wMc[k][r] * jacr[static_cast<int>(k) * nv + col];
      }
      m_J[r * kJoints + j] = lin;
      m_J[(r + 3) * kJoints + j] = ang;
    }
  }
}

// Copies m_J into a vpMatrix.
vpMatrix KatanaArm::cameraJacobian() const
{
  computeJacobian(m_model->data());
  vpMatrix J(6, kJoints);
  for (unsigned int r = 0; r < 6; ++r) {
    for (unsigned int c = 0; c < kJoints; ++c) {
      J[r][c] = m_J[r * kJoints + c];
    }
  }
  return J;
}

// Jacobian on the scratch data.
vpMatrix KatanaArm::cameraJacobian(const vpColVector &q) const
{
  checkVector(q, kJoints, "q");
  setArmKinematics(m_scratch.get(), q.data);
  computeJacobian(m_scratch.get());
  vpMatrix J(6, kJoints);
  for (unsigned int r = 0; r < 6; ++r) {
    for (unsigned int c = 0; c < kJoints; ++c) {
      J[r][c] = m_J[r * kJoints + c];
    }
  }
  return J;
}

// q_dot = (J^T J + lambda^2 I)^-1 J^T v: the 5 x 5 normal equations are positive definite.
void KatanaArm::solveDls(const double *v, double *qdot) const
{
  const Eigen::Map<const Jacobian> J(m_J.data());
  const Eigen::Map<const Eigen::Matrix<double, 6, 1>> twist(v);
  Eigen::Matrix<double, kJoints, kJoints> A = J.transpose() * J;
  A.diagonal().array() += m_options.damping * m_options.damping;
  const JointVector x = A.ldlt().solve(J.transpose() * twist);
  for (int j = 0; j < kJoints; ++j) {
    qdot[j] = x[j];
  }
}

// DLS at the live state.
vpColVector KatanaArm::jointVelocityForTwist(const vpColVector &v_c) const
{
  checkVector(v_c, 6, "v_c");
  computeJacobian(m_model->data());
  vpColVector qdot(kJoints);
  solveDls(v_c.data, qdot.data);
  return qdot;
}

// Allocating convenience overload.
TwistResult KatanaArm::applyCameraTwist(const vpColVector &v_c, double period)
{
  TwistResult result;
  applyCameraTwist(v_c, period, result);
  return result;
}

// DLS, speed scaling, range clipping, then the servo loop.
void KatanaArm::applyCameraTwist(const vpColVector &v_c, double period, TwistResult &result)
{
  checkVector(v_c, 6, "v_c");
  const double dt = m_model->timestep();
  if (!std::isfinite(period) || period < 0.5 * dt) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs::sim::KatanaArm::applyCameraTwist: period must be at least one timestep");
  }
  const int steps = std::max(1, static_cast<int>(std::lround(period / dt)));
  const double duration = steps * dt;
  mjData *d = m_model->data();

  std::array<double, kJoints> q0{};
  std::array<double, kJoints> qdot{};
  for (std::size_t j = 0; j < kJoints; ++j) {
    q0[j] = d->qpos[m_qposAdr[j]];
  }
  computeJacobian(d);
  solveDls(v_c.data, qdot.data());
  limitJointVelocity(q0, duration, qdot, result);

  const vpHomogeneousMatrix wMc0 = wMc();
  const ControlLoop loop{m_model->model(),
                         d,
                         steps,
                         dt,
                         m_qposAdr.data(),
                         m_positionActuator.data(),
                         m_velocityActuator.data(),
                         q0.data(),
                         qdot.data(),
                         m_lead.data(),
                         m_compensatedDofs.data(),
                         m_options.gravityCompensation ? static_cast<int>(m_compensatedDofs.size()) : 0};
  guardMujoco(Exception::Code::ModelError, "siftvs::sim::KatanaArm::applyCameraTwist",
              [&loop] { runControlLoop(loop); });

  result.commanded = v_c;
  result.achieved = vpExponentialMap::inverse(wMc0.inverse() * wMc(), duration);
  result.jointVelocity.resize(kJoints, false);
  for (std::size_t j = 0; j < kJoints; ++j) {
    result.jointVelocity[static_cast<unsigned int>(j)] = qdot[j];
  }
  result.duration = duration;
}

// Apart so applyCameraTwist() reads as its steps: one speed scale for all joints keeps the twist's direction.
void KatanaArm::limitJointVelocity(const std::array<double, kJoints> &q0, double duration,
                                   std::array<double, kJoints> &qdot, TwistResult &result) const
{
  double scale = 1.0;
  for (std::size_t j = 0; j < kJoints; ++j) {
    if (std::fabs(qdot[j]) > m_velocityLimit[j]) {
      scale = std::min(scale, m_velocityLimit[j] / std::fabs(qdot[j]));
    }
  }
  result.velocityScale = scale;
  for (std::size_t j = 0; j < kJoints; ++j) {
    qdot[j] *= scale;
    result.startPosition[j] = q0[j];
    result.askedVelocity[j] = qdot[j];
    const double lo = (m_lower[j] + m_options.limitMargin - q0[j]) / duration;
    const double hi = (m_upper[j] - m_options.limitMargin - q0[j]) / duration;
    const double clipped = std::min(std::max(qdot[j], std::min(lo, 0.0)), std::max(hi, 0.0));
    // Outside the margin already: only motion back towards the range is allowed.
    result.positionClipped[j] = clipped != qdot[j];
    qdot[j] = clipped;
  }
}

// Gauss-Newton on the live state: q += DLS(J, log(cMc_desired)).
IkResult KatanaArm::moveCameraTo(const vpHomogeneousMatrix &wMc_desired, int maxIterations)
{
  mjData *d = m_model->data();
  std::array<double, kJoints> q{};
  for (std::size_t j = 0; j < kJoints; ++j) {
    q[j] = d->qpos[m_qposAdr[j]];
  }
  IkResult result;
  std::array<double, kJoints> step{};
  for (int it = 0; it < maxIterations; ++it) {
    setArmKinematics(m_scratch.get(), q.data());
    const vpHomogeneousMatrix cMcd = cameraPose(*m_scratch, m_cameraId).inverse() * wMc_desired;
    const vpColVector e = vpExponentialMap::inverse(cMcd);
    computeJacobian(m_scratch.get());
    solveDls(e.data, step.data());
    double norm = 0.0;
    for (std::size_t j = 0; j < kJoints; ++j) {
      const double next = std::min(std::max(q[j] + step[j], m_lower[j]), m_upper[j]);
      norm += (next - q[j]) * (next - q[j]);
      q[j] = next;
    }
    result.iterations = it + 1;
    if (norm < kIkTolerance * kIkTolerance) {
      break;
    }
  }
  for (std::size_t j = 0; j < kJoints; ++j) {
    d->qpos[m_qposAdr[j]] = q[j];
  }
  for (int i = 0; i < m_model->model()->nv; ++i) {
    d->qvel[i] = 0.0;
  }
  holdCurrent();
  const vpHomogeneousMatrix cMcd = wMc().inverse() * wMc_desired;
  result.translationError = cMcd.getTranslationVector().frobeniusNorm();
  result.rotationError = vpThetaUVector(cMcd.getRotationMatrix()).getTheta();
  return result;
}

// Range lower bounds.
vpColVector KatanaArm::lowerLimits() const
{
  vpColVector v(kJoints);
  for (unsigned int j = 0; j < kJoints; ++j) {
    v[j] = m_lower[j];
  }
  return v;
}

// Range upper bounds.
vpColVector KatanaArm::upperLimits() const
{
  vpColVector v(kJoints);
  for (unsigned int j = 0; j < kJoints; ++j) {
    v[j] = m_upper[j];
  }
  return v;
}

// Speed limits.
vpColVector KatanaArm::velocityLimits() const
{
  vpColVector v(kJoints);
  for (unsigned int j = 0; j < kJoints; ++j) {
    v[j] = m_velocityLimit[j];
  }
  return v;
}

} // namespace siftvs::sim
