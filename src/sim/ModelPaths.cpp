#include "ModelPaths.h"

#include <cstdlib>
#include <filesystem>

#ifndef SIFTVS_SOURCE_MODELS_DIR
#error "SIFTVS_SOURCE_MODELS_DIR must be defined by the build"
#endif
#ifndef SIFTVS_INSTALL_MODELS_DIR
#error "SIFTVS_INSTALL_MODELS_DIR must be defined by the build"
#endif

namespace siftvs::sim
{

// Environment override, then build tree, then install tree.
std::string defaultModelsDir()
{
  const char *env = std::getenv("SIFTVS_MODELS_DIR");
  if (env != nullptr && *env != '\0') {
    return env;
  }
  std::error_code ec;
  if (std::filesystem::exists(std::filesystem::path(SIFTVS_SOURCE_MODELS_DIR) / "katana_6m180.xml", ec)) {
    return SIFTVS_SOURCE_MODELS_DIR;
  }
  return SIFTVS_INSTALL_MODELS_DIR;
}

// Scene file name for each kind.
std::string scenePath(SceneKind kind)
{
  const char *file = kind == SceneKind::Katana       ? "scene_katana.xml"
                     : kind == SceneKind::FreeCamera ? "scene_free_camera.xml"
                     : kind == SceneKind::Objects    ? "scene_objects.xml"
                     : kind == SceneKind::Poster     ? "scene_poster.xml"
                     : kind == SceneKind::Tabletop   ? "scene_tabletop.xml"
                     : kind == SceneKind::TabletopB  ? "scene_tabletop_b.xml"
                                                     : "scene_sparse.xml";
  return (std::filesystem::path(defaultModelsDir()) / file).string();
}

// The texture the scenes use unless replaced.
std::string defaultTexturePath()
{
  return (std::filesystem::path(defaultModelsDir()) / "assets" / "target_texture.png").string();
}

} // namespace siftvs::sim
