// libFuzzer target: the texture loader (siftvs::sim::replaceTexture from a file) on arbitrary file
// contents, into a small model with a 2d texture. Invariant: the texture replaced, or a
// siftvs::Exception (IoError, InvalidArgument) with a message; never a crash or an OpenCV exception.
#include <siftvs/sim/Model.h>

#include "Texture.h"

#include "FuzzInvariants.h"
#include "FuzzTempFile.h"

#include <memory>

using namespace siftvs;

namespace
{

sim::ModelPtr g_model;
int g_texId = -1;
std::string g_imagePath;

const char *const kModelXml = R"(<mujoco>
  <asset>
    <texture name="target" type="2d" builtin="checker" width="24" height="16" rgb1="1 1 1" rgb2="0 0 0"/>
    <material name="target" texture="target"/>
  </asset>
  <worldbody><geom type="box" size="0.1 0.1 0.01" material="target"/></worldbody>
</mujoco>)";

} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
  const std::string xmlPath = fuzz::temporaryPath("texture-model.xml");
  const std::string xml(kModelXml);
  fuzz::writeFile(xmlPath, reinterpret_cast<const std::uint8_t *>(xml.data()), xml.size());
  g_model = sim::loadModel(xmlPath);
  g_texId = mj_name2id(g_model.get(), mjOBJ_TEXTURE, "target");
  fuzz::require(g_texId >= 0, "the fuzz model has no texture");
  g_imagePath = fuzz::temporaryPath("texture-input");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  fuzz::writeFile(g_imagePath, data, size);
  try {
    sim::replaceTexture(*g_model, g_texId, g_imagePath);
  }
  catch (const siftvs::Exception &e) {
    fuzz::requireClearReason(e);
  }
  return 0;
}
