// What siftvs_live drives and reads: the robot (none, ViSP's simulated camera or Viper 850), the image
// source (a video or image sequence, a V4L2 camera, or ViSP's image simulator following the robot) and
// the camera's intrinsics.
#ifndef SIFTVS_APPS_LIVE_LIVERIG_H
#define SIFTVS_APPS_LIVE_LIVERIG_H

#include <memory>
#include <string>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpFrameGrabber.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/io/vpVideoReader.h>
#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/robot/vpSimulatorViper850.h>
#include <visp3/sensor/vpV4l2Grabber.h>

#include <siftvs/control/Robot.h>
#include <siftvs/control/VispRobot.h>
#include <siftvs/perception/GrabberObserver.h>
#include <siftvs/perception/PlaneImageGrabber.h>

#include "DryRunRobot.h"
#include "LiveOptions.h"

namespace siftvs::live
{

/*!
  A vpVideoReader that knows when it has no frame left: its end() is already true once the last frame was
  read, which open() does for a video of one frame although the next acquire() returns that frame.
*/
class VideoSource : public vpFrameGrabber
{
public:
  //! Opens \p path, its first frame into \p first. \throw vpException as vpVideoReader does.
  VideoSource(const std::string &path, vpImage<unsigned char> &first);
  void open(vpImage<unsigned char> &I) override { m_reader.open(I); }
  void open(vpImage<vpRGBa> &I) override { m_reader.open(I); }
  void acquire(vpImage<unsigned char> &I) override;
  void acquire(vpImage<vpRGBa> &I) override;
  void close() override { m_reader.close(); }
  //! True when the last frame has been acquired.
  bool ended() { return m_acquired > 0 && m_reader.end(); }

private:
  vpVideoReader m_reader;
  vpImage<vpRGBa> m_colour; // the grey acquire's colour frame
  long m_acquired = 0;
};

//! The robot, the image source and the camera one run uses. Not copyable (it owns ViSP's devices).
class LiveRig
{
public:
  //! Builds them from the settings (validated). \throw siftvs::Exception IoError, InvalidArgument.
  explicit LiveRig(const LiveSettings &settings);
  ~LiveRig();
  LiveRig(const LiveRig &) = delete;
  LiveRig &operator=(const LiveRig &) = delete;

  //! The robot the loop drives.
  control::Robot &robot() { return *m_robot; }
  //! The image source, opened.
  vpFrameGrabber &grabber() { return *m_grabber; }
  //! How the observer reads it (colour for videos, the end of a video).
  perception::GrabberObserverOptions observerOptions();
  //! The intrinsics of the images.
  const vpCameraParameters &camera() const { return m_cam; }
  //! The first frame, grey (opened from the source).
  const vpImage<unsigned char> &firstFrame() const { return m_first; }
  //! With --simulate: the view from the goal (the default reference). \throw siftvs::Exception otherwise.
  vpImage<unsigned char> goalView();
  //! With a simulated robot: the camera's pose in the goal camera frame, c*Mc (the simulator's truth, for scoring).
  vpHomogeneousMatrix goalMc() const;
  //! True when the source is a video or sequence that has no frame left.
  bool inputEnded();
  //! One line: what was built.
  const std::string &description() const { return m_description; }

private:
  //! The intrinsics from --intrinsics or --fx.., at the first frame's size.
  void readIntrinsics(const LiveSettings &settings);
  //! The simulated robot at the goal, then moved to --start.
  void placeSimulatedRobot(const LiveSettings &settings);

  std::unique_ptr<vpSimulatorCamera> m_cameraSim;
  std::unique_ptr<vpSimulatorViper850> m_viper;
  std::unique_ptr<control::Robot> m_robot;
  std::unique_ptr<VideoSource> m_video;
  std::unique_ptr<vpV4l2Grabber> m_v4l2;
  std::unique_ptr<perception::PlaneImageGrabber> m_plane;
  vpFrameGrabber *m_grabber = nullptr;
  vpCameraParameters m_cam;
  vpImage<unsigned char> m_first;
  vpHomogeneousMatrix m_wMgoal; // the goal camera, robot frame (simulated robots)
  std::string m_description;
};

} // namespace siftvs::live

#endif
