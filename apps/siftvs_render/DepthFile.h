// siftvs_render's depth output: a rendered depth image written as a file, with the pixels where
// nothing was hit (Renderer::isNoHit) marked.
#ifndef SIFTVS_APPS_RENDER_DEPTHFILE_H
#define SIFTVS_APPS_RENDER_DEPTHFILE_H

#include <string>

#include <opencv2/core.hpp>

#include <siftvs/sim/Renderer.h>

namespace siftvs::render
{

/*!
  Writes \p depth (CV_32FC1, metres along the optical axis, from \p renderer) to \p path by its extension:
  .png 16-bit millimetres, 0 = no hit; .tif/.tiff and .npy (NumPy format 1.0) float32 metres, NaN = no hit.
  \throw siftvs::Exception InvalidArgument for another extension, IoError when the file cannot be written.
*/
void writeDepth(const std::string &path, const cv::Mat &depth, const sim::Renderer &renderer);

} // namespace siftvs::render

#endif
