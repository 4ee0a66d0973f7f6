#include "RenderedSequence.h"

#include <opencv2/imgproc.hpp>
#include <visp3/core/vpExponentialMap.h>

#include <siftvs/sim/FreeCamera.h>
#include <siftvs/sim/Model.h>
#include <siftvs/sim/Renderer.h>
#include <siftvs/sim/Scene.h>
#include <siftvs/sim/SceneSetup.h>

namespace siftvs::bench
{

namespace
{

// pixel homography of the target plane (z = 0 in o) seen from a camera at cMo: p ~ K [r1 r2 t] (X, Y, 1)
cv::Matx33d planeToImage(const vpCameraParameters &cam, const vpHomogeneousMatrix &cMo)
{
  const cv::Matx33d K(cam.get_px(), 0, cam.get_u0(), 0, cam.get_py(), cam.get_v0(), 0, 0, 1);
  const cv::Matx33d M(cMo[0][0], cMo[0][1], cMo[0][3], cMo[1][0], cMo[1][1], cMo[1][3], cMo[2][0], cMo[2][1],
                      cMo[2][3]);
  return K * M;
}

// grey render of the free camera at wMc
cv::Mat renderGray(sim::Renderer &renderer, sim::Model &model, sim::FreeCamera &camera, const vpHomogeneousMatrix &wMc)
{
  camera.setPose(wMc);
  cv::Mat bgr, gray;
  renderer.renderBgr(model.data(), camera.cameraId(), bgr);
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

} // namespace

// start pose, then geometric decay of the start displacement's twist towards the reference pose
RenderedSequence recordSequence(const SequenceSpec &spec)
{
  sim::SceneSpec scene;
  scene.scene = "free";
  scene.render = sim::RenderOptions{spec.width, spec.height, false, 2000};
  sim::SceneSetup setup(scene);
  if (spec.textureDetail < 1.0) {
    const cv::Mat texture = setup.targetTexture();
    cv::Mat coarse;
    cv::resize(texture, coarse, cv::Size(), spec.textureDetail, spec.textureDetail, cv::INTER_AREA);
    setup.setTargetTexture(coarse); // enlarged back bilinearly to the texture's size
  }
  sim::Model &model = setup.model();
  sim::FreeCamera camera(model);
  sim::Renderer &renderer = setup.renderer();
  RenderedSequence seq;
  seq.cam = renderer.cameraParameters(camera.cameraId());
  const vpHomogeneousMatrix wMcRef = sim::referenceCameraPose(model, camera.cameraId());
  model.forward();
  const vpHomogeneousMatrix wMo = sim::targetGeometry(model).wMo;
  const cv::Matx33d Href = planeToImage(seq.cam, wMcRef.inverse() * wMo);
  seq.reference = renderGray(renderer, model, camera, wMcRef);

  const vpColVector twist = vpExponentialMap::inverse(sim::displacementToPose(spec.start), 1.0);
  double s = 1.0;
  for (int k = 0; k < spec.frames; ++k, s *= spec.decay) {
    const vpHomogeneousMatrix wMc = wMcRef * vpExponentialMap::direct(twist * s, 1.0);
    seq.frames.push_back(renderGray(renderer, model, camera, wMc));
    seq.trueH.push_back(planeToImage(seq.cam, wMc.inverse() * wMo) * Href.inv());
  }
  return seq;
}

} // namespace siftvs::bench
