#include "LiveRig.h"

#include <cmath>
#include <sstream>
#include <vector>

#include <visp3/core/vpIoTools.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpXmlParserCamera.h>
#include <visp3/io/vpImageIo.h>

#include <siftvs/Exception.h>

namespace siftvs::live
{
namespace
{

constexpr unsigned int kSimulatedRows = 480;
constexpr unsigned int kSimulatedCols = 640;
constexpr double kSimulatedFocal = 502.3; // px, the poster scene's camera
constexpr double kGoalDistance = 0.6;     // m, the simulated camera's goal above the plane's centre

// "dx dy dz rx ry rz" (mm, deg; rotation as Rxyz) as a displacement
vpHomogeneousMatrix displacementOf(const std::string &text)
{
  std::istringstream in(text);
  std::vector<double> d;
  for (double value; in >> value;) {
    d.push_back(value);
  }
  if (d.size() != 6 || !in.eof()) {
    throw Exception(Exception::Code::InvalidArgument,
                    "--start needs six numbers \"dx dy dz rx ry rz\" (mm, deg), got \"" + text + "\"");
  }
  for (const double value : d) {
    if (!std::isfinite(value)) {
      throw Exception(Exception::Code::InvalidArgument, "--start has a value that is not finite");
    }
  }
  const double deg = M_PI / 180.0;
  return vpHomogeneousMatrix(vpTranslationVector(1e-3 * d[0], 1e-3 * d[1], 1e-3 * d[2]),
                             vpRotationMatrix(vpRxyzVector(d[3] * deg, d[4] * deg, d[5] * deg)));
}


// the texture, grey
vpImage<unsigned char> readTexture(const std::string &path)
{
  vpImage<unsigned char> texture;
  try {
    vpImageIo::read(texture, path);
  }
  catch (const vpException &e) {
    throw Exception(Exception::Code::IoError, "cannot read --simulate " + path + ": " + e.getStringMessage());
  }
  return texture;
}

} // namespace


// colour reads: vpVideoReader's grey read never ends a video of unknown length
VideoSource::VideoSource(const std::string &path, vpImage<unsigned char> &first)
{
  m_reader.setFileName(path);
  vpImage<vpRGBa> colour;
  m_reader.open(colour); // reads the first frame; the first acquire() returns it again
  vpImageConvert::convert(colour, first, 1);
  width = m_reader.getWidth();
  height = m_reader.getHeight();
  init = true;
}


// the next frame, counted
void VideoSource::acquire(vpImage<unsigned char> &I)
{
  acquire(m_colour);
  // one thread: ViSP's OpenMP team spins for milliseconds after a conversion, on the cores the alignment's threads
  // need (measured on 2 cores: 5.9 ms of perception and control a frame against 3.2 ms)
  vpImageConvert::convert(m_colour, I, 1);
}


// the next frame, counted
void VideoSource::acquire(vpImage<vpRGBa> &I)
{
  m_reader.acquire(I);
  ++m_acquired;
}


// the robot first (a simulated camera's view follows it), then the source, then the intrinsics
LiveRig::LiveRig(const LiveSettings &s)
{
  std::ostringstream description;
  switch (s.robot) {
  case RobotKind::None:
    m_robot = std::make_unique<DryRunRobot>();
    description << "dry run (nothing moves)";
    break;
  case RobotKind::CameraSim: {
    m_cameraSim = std::make_unique<vpSimulatorCamera>();
    control::VispRobotOptions options;
    options.realTime = false; // it moves by exactly one period per twist
    m_robot = std::make_unique<control::VispRobot>(*m_cameraSim, options);
    description << "ViSP's vpSimulatorCamera";
    break;
  }
  case RobotKind::Viper850Sim: {
    m_viper = std::make_unique<vpSimulatorViper850>(false); // no window of its own
    m_viper->setVerbose(false);
    m_viper->setConstantSamplingTimeMode(true); // one sampling time per twist, however slow the frame
    m_viper->setSamplingTime(s.period);
    m_robot = std::make_unique<control::VispRobot>(*m_viper);
    description << "ViSP's vpSimulatorViper850 (constant sampling time)";
    break;
  }
  }

  if (!s.video.empty()) {
    try {
      m_video = std::make_unique<VideoSource>(s.video, m_first);
    }
    catch (const vpException &e) {
      throw Exception(Exception::Code::IoError, "cannot open --video " + s.video + ": " + e.getStringMessage());
    }
    m_grabber = m_video.get();
    description << ", images from " << s.video;
  }
  else if (!s.v4l2.empty()) {
    m_v4l2 = std::make_unique<vpV4l2Grabber>();
    try {
      m_v4l2->setDevice(s.v4l2);
      m_v4l2->setScale(1); // full resolution (ViSP's default halves it)
      m_v4l2->open(m_first);
      m_v4l2->acquire(m_first);
    }
    catch (const vpException &e) {
      throw Exception(Exception::Code::IoError, "cannot open --v4l2 " + s.v4l2 + ": " + e.getStringMessage());
    }
    m_grabber = m_v4l2.get();
    description << ", images from " << s.v4l2;
  }
  readIntrinsics(s);
  if (!s.simulate.empty()) {
    placeSimulatedRobot(s);
    perception::TexturedPlane plane;
    plane.texture = readTexture(s.simulate);
    plane.wMo = m_wMgoal * vpHomogeneousMatrix(0, 0, kGoalDistance, 0, 0, 0);
    control::Robot &robot = *m_robot;
    m_plane = std::make_unique<perception::PlaneImageGrabber>(plane, m_cam, kSimulatedRows, kSimulatedCols,
                                                              [&robot] { return robot.pose(); });
    m_plane->acquire(m_first);
    m_grabber = m_plane.get();
    description << ", images from ViSP's image simulator (" << s.simulate << " on a 0.8 x 0.6 m plane)";
  }
  m_description = description.str();
}


LiveRig::~LiveRig()
{
  if (m_robot) {
    m_robot->stop();
  }
}


// --intrinsics (at the first frame's size) or --fx --fy --u0 --v0; the simulator's own camera by default
void LiveRig::readIntrinsics(const LiveSettings &s)
{
  if (!s.intrinsics.empty()) {
    vpXmlParserCamera parser;
    if (parser.parse(m_cam, s.intrinsics, s.cameraName, vpCameraParameters::perspectiveProjWithoutDistortion,
                     m_first.getWidth(), m_first.getHeight()) != vpXmlParserCamera::SEQUENCE_OK) {
      throw Exception(Exception::Code::IoError, "no camera \"" + s.cameraName + "\" without distortion at " +
                                                    std::to_string(m_first.getWidth()) + "x" +
                                                    std::to_string(m_first.getHeight()) + " in " + s.intrinsics);
    }
  }
  else if (s.fx > 0.0) {
    m_cam.initPersProjWithoutDistortion(s.fx, s.fy, s.u0, s.v0);
  }
  else {
    m_cam.initPersProjWithoutDistortion(kSimulatedFocal, kSimulatedFocal, (kSimulatedCols - 1) / 2.0,
                                        (kSimulatedRows - 1) / 2.0);
  }
}


// the goal where the robot is now (a reachable pose), the robot then moved to --start from it
void LiveRig::placeSimulatedRobot(const LiveSettings &s)
{
  const vpHomogeneousMatrix goalMstart = displacementOf(s.start);
  if (m_cameraSim) {
    m_wMgoal = vpHomogeneousMatrix();
  }
  else {
    m_wMgoal = m_robot->pose();
  }
  const control::RobotStatus status = m_robot->moveTo(m_wMgoal * goalMstart);
  if (!status.ok()) {
    throw Exception(Exception::Code::InvalidArgument, "--start: " + status.message);
  }
}


// colour reads for videos, and their end
perception::GrabberObserverOptions LiveRig::observerOptions()
{
  perception::GrabberObserverOptions options;
  if (m_video) {
    options.colour = true;
    VideoSource *video = m_video.get();
    options.ended = [video] { return video->ended(); };
  }
  return options;
}


// the view from the goal
vpImage<unsigned char> LiveRig::goalView()
{
  if (!m_plane) {
    throw Exception(Exception::Code::InvalidArgument, "the goal's view exists only with --simulate");
  }
  vpImage<unsigned char> I;
  m_plane->render(m_wMgoal, I);
  return I;
}


// c*Mc
vpHomogeneousMatrix LiveRig::goalMc() const { return m_wMgoal.inverse() * m_robot->pose(); }


// a video or sequence with no frame left
bool LiveRig::inputEnded() { return m_video && m_video->ended(); }

} // namespace siftvs::live
