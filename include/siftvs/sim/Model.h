/*!
  \file Model.h
  \brief Loading a MuJoCo model and owning its mjModel and mjData.
*/
#ifndef SIFTVS_SIM_MODEL_H
#define SIFTVS_SIM_MODEL_H

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace siftvs::sim
{

//! Deleter of an mjModel (mj_deleteModel).
struct ModelDeleter
{
  //! Frees the model.
  void operator()(mjModel *m) const noexcept { mj_deleteModel(m); }
};

//! Deleter of an mjData (mj_deleteData).
struct DataDeleter
{
  //! Frees the data.
  void operator()(mjData *d) const noexcept { mj_deleteData(d); }
};

//! Owning pointer to an mjModel.
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
//! Owning pointer to an mjData.
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/*!
  \brief Compiles an MJCF file.

  \param xmlPath   model file; relative asset paths resolve against its directory
  \param[out] warning compiler warning, or "" (may be null)
  \throws siftvs::Exception IoError if the file does not exist or cannot be read, ModelError if
          MuJoCo cannot parse or compile it (bad XML, missing texture, ...); the message contains
          MuJoCo's own.
*/
ModelPtr loadModel(const std::string &xmlPath, std::string *warning = nullptr);

//! Allocates an mjData for m; throws siftvs::Exception ModelError if MuJoCo fails.
DataPtr makeData(const mjModel *m);

/*!
  \brief A compiled model with one simulation state.

  All MuJoCo calls made here are guarded (siftvs' own MuJoCo error handler): an mju_error becomes a
  siftvs::Exception instead of terminating the process. Movable, not copyable; a Renderer,
  FreeCamera or KatanaArm keeps a pointer to it, so do not move it while they exist.
*/
class Model
{
public:
  //! Loads xmlPath (see loadModel()), allocates the data and runs mj_forward.
  explicit Model(const std::string &xmlPath);

  //! The compiled model.
  const mjModel *model() const noexcept { return m_model.get(); }
  //! The compiled model, for run-time edits (textures, options).
  mjModel *model() noexcept { return m_model.get(); }
  //! The simulation state.
  const mjData *data() const noexcept { return m_data.get(); }
  //! The simulation state.
  mjData *data() noexcept { return m_data.get(); }

  //! Path the model was loaded from.
  const std::string &path() const noexcept { return m_path; }
  //! Warning issued by MuJoCo's compiler while loading, "" if none.
  const std::string &loadWarning() const noexcept { return m_loadWarning; }

  //! mj_forward: recomputes every derived quantity from qpos, qvel, ctrl, mocap.
  void forward();
  //! Advances the physics by n steps of the model timestep (mj_step).
  void step(int n = 1);
  //! mj_resetData then mj_forward: the model's default state.
  void reset();
  //! mj_resetDataKeyframe then mj_forward; throws InvalidArgument if the keyframe does not exist.
  void resetToKeyframe(const std::string &keyframe);

  //! Id of a named object, or -1.
  int findId(mjtObj type, const std::string &name) const noexcept;
  //! Id of a named object; throws siftvs::Exception InvalidArgument if there is none.
  int id(mjtObj type, const std::string &name) const;

  //! Sum of the mjData warning counters (instability, contact and constraint overflow, ...).
  int simulationWarnings() const noexcept;
  //! Physics timestep in seconds.
  double timestep() const noexcept { return m_model->opt.timestep; }

private:
  std::string m_path;
  std::string m_loadWarning;
  ModelPtr m_model;
  DataPtr m_data;
};

} // namespace siftvs::sim

#endif
