#include <siftvs/sim/Model.h>

#include <siftvs/Exception.h>

#include <fstream>

#include "ErrorHandler.h"

namespace siftvs::sim
{
namespace
{

constexpr int kErrorBufferSize = 1024;

} // namespace

// mj_loadXML reports errors through its buffer: no guard is needed (its compiler runs with its own
// handlers and unwinds with C++ exceptions internally).
ModelPtr loadModel(const std::string &xmlPath, std::string *warning)
{
  installErrorHandlers();
  char error[kErrorBufferSize] = "";
  ModelPtr m(mj_loadXML(xmlPath.c_str(), nullptr, error, kErrorBufferSize));
  if (!m) {
    const bool readable = static_cast<bool>(std::ifstream(xmlPath));
    throw Exception(readable ? Exception::Code::ModelError : Exception::Code::IoError,
                    "siftvs::sim: cannot load model '" + xmlPath + "': " + error);
  }
  if (warning != nullptr) {
    *warning = error;
  }
  return m;
}

// mj_makeData may raise mju_error (out of memory), hence the guard.
DataPtr makeData(const mjModel *m)
{
  mjData *d = nullptr;
  guardMujoco(Exception::Code::ModelError, "mj_makeData", [&] { d = mj_makeData(m); });
  if (d == nullptr) {
    throw Exception(Exception::Code::ModelError, "mj_makeData: allocation failed");
  }
  return DataPtr(d);
}

// Loads, allocates and brings the derived quantities up to date.
Model::Model(const std::string &xmlPath)
  : m_path(xmlPath), m_model(loadModel(xmlPath, &m_loadWarning)), m_data(makeData(m_model.get()))
{
  forward();
}

// Guarded mj_forward.
void Model::forward()
{
  const mjModel *m = m_model.get();
  mjData *d = m_data.get();
  guardMujoco(Exception::Code::ModelError, "mj_forward", [m, d] { mj_forward(m, d); });
}

// Guarded loop of mj_step, one guard for all n steps.
void Model::step(int n)
{
  const mjModel *m = m_model.get();
  mjData *d = m_data.get();
  guardMujoco(Exception::Code::ModelError, "mj_step", [m, d, n] {
    for (int i = 0; i < n; ++i) {
      mj_step(m, d);
    }
  });
}

// Default state.
void Model::reset()
{
  mj_resetData(m_model.get(), m_data.get());
  forward();
}

// Keyframe state.
void Model::resetToKeyframe(const std::string &keyframe)
{
  const int key = id(mjOBJ_KEY, keyframe);
  mj_resetDataKeyframe(m_model.get(), m_data.get(), key);
  forward();
}

// Name lookup, -1 when absent.
int Model::findId(mjtObj type, const std::string &name) const noexcept
{
  return mj_name2id(m_model.get(), type, name.c_str());
}

// Name lookup that throws when absent.
int Model::id(mjtObj type, const std::string &name) const
{
  const int i = findId(type, name);
  if (i < 0) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs::sim: model '" + m_path + "' has no " + mju_type2Str(type) + " named '" + name + "'");
  }
  return i;
}

// Adds up every warning counter of mjData.
int Model::simulationWarnings() const noexcept
{
  int total = 0;
  for (int i = 0; i < mjNWARNING; ++i) {
    total += m_data->warning[i].number;
  }
  return total;
}

} // namespace siftvs::sim
