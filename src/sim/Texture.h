/*!
  \file Texture.h
  \brief Replacing a model's 2d texture by a user image at run time (PNG, JPEG, anything OpenCV reads).

  MuJoCo 2.2 decodes only PNG, so the image is decoded with OpenCV, resized to the texture's size
  in the model and written into mjModel::tex_rgb, top row first (the layout MuJoCo's own PNG loader
  produces). An existing Renderer must then re-upload it with Renderer::uploadTexture().

  Internal to siftvs::sim (src/sim/, not installed; tests reach it through siftvs_sim_internal).
*/
#ifndef SIFTVS_SIM_TEXTURE_H
#define SIFTVS_SIM_TEXTURE_H

#include <mujoco/mujoco.h>
#include <opencv2/core/mat.hpp>

#include <string>

namespace siftvs::sim
{

/*!
  \brief Overwrites 2d or cube texture texId of m with an image (8-bit grey, BGR or BGRA, as OpenCV stores it).
  A cube texture is its six faces stacked, width × 6·width, as MuJoCo holds it.

  The image is resized to the texture's width x height (area averaging when shrinking, bilinear
  when enlarging), so its aspect ratio is not kept: the image covers the textured face exactly.
  \throws siftvs::Exception InvalidArgument if texId is not a 2d or cube texture or the image is empty or
          not 8-bit with 1, 3 or 4 channels
*/
void replaceTexture(mjModel &m, int texId, const cv::Mat &image);

/*!
  \brief Loads a PNG or JPEG file and overwrites 2d texture texId of m with it (see the overload).
  \throws siftvs::Exception IoError if the file is missing, is not PNG or JPEG (by its first bytes),
  declares more than 16384 px per side or 2^26 px in all (a PNG's IHDR, a JPEG's frame header: checked
  before decoding, which allocates and may fill the declared size), has no JPEG frame header before its data, or cannot be decoded
*/
void replaceTexture(mjModel &m, int texId, const std::string &imagePath);

//! Copy of 2d or cube texture texId of m (a cube's faces stacked) as a BGR cv::Mat (top row first), e.g. to compare with a file.
cv::Mat textureImage(const mjModel &m, int texId);

} // namespace siftvs::sim

#endif
