/*!
  \file KatanaArm.h
  \brief The Katana 6M180 with its eye-in-hand camera: camera-frame twists to joint motion through
  the camera Jacobian, with joint limits, simulated with MuJoCo's position/velocity servos.

  Frames: w is the world (the Katana base frame, z up); c is the eye-in-hand camera frame in the
  vision convention (x right, y down, z forward). A twist v_c = (v, w) is the velocity of the camera
  origin and the angular velocity of the camera, both expressed in the current c, in m/s and rad/s;
  this is the twist vpExponentialMap and vpSimulatorCamera use.
*/
#ifndef SIFTVS_SIM_KATANAARM_H
#define SIFTVS_SIM_KATANAARM_H

#include <siftvs/sim/Model.h>
#include <siftvs/sim/Scene.h>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>

#include <array>
#include <string>
#include <vector>

namespace siftvs::sim
{

//! Settings of KatanaArm.
struct KatanaOptions
{
  std::string cameraName = names::kKatanaCamera; //!< the eye-in-hand camera
  /*! Damping lambda of the damped least squares q_dot = (J^T J + lambda^2 I)^-1 J^T v_c. J mixes
      m/rad (linear rows) and rad/rad (angular rows); at the reference pose its smallest singular
      value is 0.077, so 1e-3 biases the solution by about 2e-4 relative (lambda^2 / sigma^2) while
      keeping it bounded near singularities. */
  double damping = 1e-3;
  //! Distance in rad kept from each joint's position limit when commanding motions.
  double limitMargin = 0.01;
  /*! Adds qfrc_applied = qfrc_bias (gravity, Coriolis and centrifugal forces) on the arm's joints at
      every physics step: MuJoCo 2.2 has no gravcomp, and the servos then only handle tracking
      errors, so the camera pose equals the forward kinematics of the commanded joints. */
  bool gravityCompensation = true;
  /*!
    A wrong hand-eye calibration for KatanaRobot (the arm itself ignores it): where the robot believes the
    camera is mounted, \f$ {}^c\mathbf M_{c'} \f$ (m), unknown to the controller; identity (the default):
    none. See KatanaRobot::setHandEyeError().
  */
  vpHomogeneousMatrix cMcBelieved;
};

//! What applyCameraTwist() did in one control period.
struct TwistResult
{
  vpColVector commanded;                 //!< the requested twist v_c (6), camera frame at the start
  vpColVector achieved;                  //!< twist actually achieved (6): vpExponentialMap::inverse(c0Mc1, duration)
  vpColVector jointVelocity;             //!< joint velocities sent to the servos after limiting (5), rad/s
  double duration = 0.0;                 //!< simulated time in s (the period rounded to whole physics steps)
  double velocityScale = 1.0;            //!< factor (<= 1) applied to q_dot to respect the joint speed limits
  std::array<bool, 5> positionClipped{}; //!< joints whose velocity was cut to stay inside their range
  std::array<double, 5> startPosition{}; //!< joint positions at the start of the period, rad
  std::array<double, 5> askedVelocity{}; //!< joint velocities the twist asked for, after the speed scaling, rad/s
  //! True if any joint limit (speed or position) changed the commanded motion.
  bool limited() const
  {
    bool any = velocityScale < 1.0;
    for (bool c : positionClipped) {
      any = any || c;
    }
    return any;
  }
};

//! Outcome of KatanaArm::moveCameraTo().
struct IkResult
{
  double translationError = 0.0; //!< |t| of cMc_desired at the end, metres
  double rotationError = 0.0;    //!< rotation angle of cMc_desired at the end, rad
  int iterations = 0;            //!< Gauss-Newton iterations used
};

/*!
  \brief The 5 arm joints (J1 pan, J2 and J3 lift, J4 wrist pitch, J5 wrist roll) of a model that
  includes models/katana_6m180.xml.

  The physics state lives in the Model; this object keeps preallocated work buffers, so calling
  applyCameraTwist() in a loop does not allocate except for the vpColVectors of a returned
  TwistResult (use the overload taking a TwistResult& to reuse one).
*/
class KatanaArm
{
public:
  //! Number of arm joints.
  static constexpr int kJoints = 5;

  /*!
    \param model a model including katana_6m180.xml; must outlive this object
    \param options camera name, damping, limit margin, gravity compensation
    \throws siftvs::Exception InvalidArgument if joints, actuators or the camera are missing
  */
  explicit KatanaArm(Model &model, const KatanaOptions &options = {});

  //! Resets the whole state to a keyframe and makes the servos hold its arm configuration.
  void reset(const std::string &keyframe = names::kReferenceKey);
  /*!
    \brief Sets the arm joints to q (5, rad), zero velocity, servos holding q; fingers unchanged.
    \throws siftvs::Exception InvalidArgument if q has not 5 entries or is outside the joint ranges
  */
  void reset(const vpColVector &q);

  //! Arm joint positions (5), rad.
  vpColVector q() const;
  //! Arm joint velocities (5), rad/s.
  vpColVector qdot() const;
  //! Camera pose wMc (vision convention) of the current state.
  vpHomogeneousMatrix wMc() const;
  //! Camera pose wMc for arm joints q (5), other joints as in the current state; state untouched.
  vpHomogeneousMatrix forwardKinematics(const vpColVector &q) const;

  /*!
    \brief The camera Jacobian cJq (6 x 5) at the current state: v_c = cJq q_dot, with v_c = (v, w)
    in the camera frame (rows) and the arm joint velocities (columns). Computed with mj_jac at the
    camera position and rotated into the camera frame.
  */
  vpMatrix cameraJacobian() const;
  //! cameraJacobian() at arm joints q (5); state untouched.
  vpMatrix cameraJacobian(const vpColVector &q) const;

  //! Damped least-squares joint velocities (5) for a camera twist v_c (6), before any limit.
  vpColVector jointVelocityForTwist(const vpColVector &v_c) const;

  /*!
    \brief Moves the camera by a camera-frame twist for one control period, through the physics.

    q_dot from damped least squares is scaled down uniformly if a joint would exceed its speed
    limit, then each joint's velocity is cut so that it ends the period at least limitMargin inside
    its range. The position servos then track q0 + q_dot t (velocity servos get q_dot) for
    round(period / timestep) physics steps, with gravity compensation if enabled.
    \param v_c    (vx, vy, vz, wx, wy, wz) in the current camera frame, m/s and rad/s
    \param period control period in seconds (e.g. 0.04), at least one timestep
    \return the achieved twist and what the limits did
    \throws siftvs::Exception InvalidArgument for a bad v_c or period, ModelError if MuJoCo fails
  */
  TwistResult applyCameraTwist(const vpColVector &v_c, double period);
  //! As above, reusing result's vectors.
  void applyCameraTwist(const vpColVector &v_c, double period, TwistResult &result);

  /*!
    \brief Kinematically places the camera as close as possible to wMc_desired (damped Gauss-Newton
    on the camera twist error, joints clamped to their ranges), then holds there at rest. With 5
    joints not every pose is reachable: check the returned residual.
  */
  IkResult moveCameraTo(const vpHomogeneousMatrix &wMc_desired, int maxIterations = 100);

  //! Holds the current configuration: servo targets = current q, zero velocity targets.
  void hold() { holdCurrent(); }

  //! Lower joint limits (5), rad.
  vpColVector lowerLimits() const;
  //! Upper joint limits (5), rad.
  vpColVector upperLimits() const;
  //! Joint speed limits (5), rad/s, from the model's custom numeric "katana/velocity_limit".
  vpColVector velocityLimits() const;
  //! Id of the eye-in-hand camera, for the Renderer.
  int cameraId() const noexcept { return m_cameraId; }
  //! The settings in use.
  const KatanaOptions &options() const noexcept { return m_options; }

private:
  //! Fills m_J (6 x 5, camera frame) from data d.
  void computeJacobian(const mjData *d) const;
  //! Solves the damped least squares for m_J and v into qdot.
  void solveDls(const double *v, double *qdot) const;
  //! Scales \p qdot down to the velocity limits, then clips it so that no joint leaves its range (less the margin)
  //! within \p duration from \p q0; records the scale, start, asked velocity and clipped joints in \p result.
  void limitJointVelocity(const std::array<double, kJoints> &q0, double duration, std::array<double, kJoints> &qdot,
                          TwistResult &result) const;
  //! Sets qpos of the arm in d and updates the kinematics needed by mj_jac and the camera pose.
  void setArmKinematics(mjData *d, const double *q) const;
  //! Servo targets that hold the current configuration.
  void holdCurrent();

  Model *m_model;
  KatanaOptions m_options;
  int m_cameraId = -1;
  int m_cameraBody = -1;
  std::array<int, kJoints> m_qposAdr{};
  std::array<int, kJoints> m_dofAdr{};
  std::array<int, kJoints> m_positionActuator{};
  std::array<int, kJoints> m_velocityActuator{}; // -1 if the model has none
  std::array<double, kJoints> m_lower{};
  std::array<double, kJoints> m_upper{};
  std::array<double, kJoints> m_velocityLimit{};
  std::array<double, kJoints> m_lead{};          // passive damping / kp: position lead per unit velocity
  std::vector<int> m_compensatedDofs;            // arm and finger dofs
  DataPtr m_scratch;                             // for forwardKinematics() and Jacobians at other q
  mutable std::vector<mjtNum> m_jacp;            // 3 x nv
  mutable std::vector<mjtNum> m_jacr;            // 3 x nv
  mutable std::array<double, 6 * kJoints> m_J{}; // row-major 6 x 5, camera frame
};

} // namespace siftvs::sim

#endif
