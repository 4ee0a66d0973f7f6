// libFuzzer target: perception::VisualMemory::load on arbitrary memory.json contents, beside one valid
// key view image (view_000.png, written once). Invariant: a memory whose goal is one of its views, each
// with a positive finite Z* and a reference, and whose links join views it has; or a siftvs::Exception
// with a message (never a JSON or OpenCV exception escaping, never a bare cast of a bad number).
#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <siftvs/perception/VisualMemory.h>

#include "FuzzInvariants.h"
#include "FuzzTempFile.h"

#include <cmath>

using namespace siftvs;

namespace
{

// the memory's directory, with a textured 96x72 image SIFT finds keypoints in
const std::string &memoryDirectory()
{
  static const std::string directory = [] {
    const std::filesystem::path dir = fuzz::temporaryPath("memory");
    std::filesystem::create_directories(dir);
    cv::Mat image(72, 96, CV_8UC1);
    cv::randu(image, 0, 255);
    cv::GaussianBlur(image, image, cv::Size(5, 5), 1.5);
    if (!cv::imwrite((dir / "view_000.png").string(), image)) {
      std::abort();
    }
    return dir.string();
  }();
  return directory;
}

} // namespace


extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const std::string &dir = memoryDirectory();
  fuzz::writeFile(dir + "/memory.json", data, size);
  try {
    const auto memory = perception::VisualMemory::load(dir);
    fuzz::require(memory->size() >= 1 && memory->goal() < memory->size(), "goal out of the memory");
    for (std::size_t i = 0; i < memory->size(); ++i) {
      const double z = memory->view(i).desiredDepth;
      fuzz::require(std::isfinite(z) && z > 0.0, "a Z* that is not positive and finite");
      fuzz::require(memory->reference(i) != nullptr, "a view without its reference");
    }
    for (const control::ViewLink &l : memory->graph().links()) {
      fuzz::require(l.a < memory->size() && l.b < memory->size() && l.a != l.b, "a link out of the memory");
    }
  }
  catch (const siftvs::Exception &e) {
    fuzz::requireClearReason(e);
  }
  return 0;
}
