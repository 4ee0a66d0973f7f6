/*!
  \file ModelPaths.h
  \brief Where the shipped scene files are: the source tree's models/ in a build tree, or
  PREFIX/share/siftvs/models once installed, or $SIFTVS_MODELS_DIR.

  Internal to siftvs::sim (src/sim/, not installed; tests reach it through siftvs_sim_internal).
*/
#ifndef SIFTVS_SIM_MODELPATHS_H
#define SIFTVS_SIM_MODELPATHS_H

#include <string>

namespace siftvs::sim
{

//! The shipped scenes.
enum class SceneKind
{
  Katana,     //!< scene_katana.xml: Katana 6M180 with eye-in-hand camera
  FreeCamera, //!< scene_free_camera.xml: mocap-driven free-flying camera
  Objects,    //!< scene_objects.xml: boxes and cylinders on the target, Katana and free camera
  Poster,     //!< scene_poster.xml: a 0.8 x 0.6 m poster, a free 640x480 camera 0.60 m above it (the look-at protocol)
  Tabletop, //!< scene_tabletop.xml: ten distinct objects 3-28 cm tall on a table, the same free camera 0.50 m above the goal
  TabletopB, //!< scene_tabletop_b.xml: the tabletop's second arrangement (other objects, textures and layout)
  Sparse     //!< scene_sparse.xml: one small package (6 % of the image) on a plain table, as a real desk
};

/*!
  \brief Directory holding katana_6m180.xml and the scene files.

  Order: the environment variable SIFTVS_MODELS_DIR if set and non-empty; else the source tree's
  models/ directory recorded at build time, if it still exists; else the installed
  ${CMAKE_INSTALL_FULL_DATADIR}/siftvs/models.
*/
std::string defaultModelsDir();

//! Full path of a shipped scene file in defaultModelsDir().
std::string scenePath(SceneKind kind);

//! Full path of the default target texture (assets/target_texture.png in defaultModelsDir()).
std::string defaultTexturePath();

} // namespace siftvs::sim

#endif
