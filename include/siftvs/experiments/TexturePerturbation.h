/*!
  \file TexturePerturbation.h
  \brief A target that no longer looks like its reference: the perturbation of the ViT-VS protocol
  (random erasing, brightness, contrast and static noise printed on the poster), drawn anew for
  each start from the clean texture, and its parts alone for the ablation.

  The reference image is always taken of the clean texture; the current images see the perturbed
  one. Unlike ImagePerturber's per-frame noise, everything here is static: it moves with the
  target, so a servo cannot average it out over frames.
*/
#ifndef SIFTVS_EXPERIMENTS_TEXTUREPERTURBATION_H
#define SIFTVS_EXPERIMENTS_TEXTUREPERTURBATION_H

#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include <siftvs/EnumNames.h>

namespace siftvs::experiments
{

//! Which parts of the ViT-VS perturbation are applied to the target's texture.
enum class TexturePerturbation
{
  None,               //!< the clean texture
  Vitvs,              //!< all four parts, in the order erase, brightness, contrast, static noise
  Erase,              //!< the random erasing alone
  BrightnessContrast, //!< the brightness and contrast factors alone
  StaticNoise         //!< the static Gaussian noise alone
};

} // namespace siftvs::experiments

//! The names of TexturePerturbation, as `--perturbation` takes them and protocol.json writes them.
template <>
struct siftvs::EnumNames<siftvs::experiments::TexturePerturbation>
{
  using E = siftvs::experiments::TexturePerturbation;         //!< the enum named
  static constexpr const char *what = "texture perturbation"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 5> table = {{{E::None, "none"},
                                                        {E::Vitvs, "vitvs"},
                                                        {E::Erase, "erase"},
                                                        {E::BrightnessContrast, "brightness-contrast"},
                                                        {E::StaticNoise, "static-noise"}}};
};

namespace siftvs::experiments
{

//! Name of a texture perturbation (EnumNames<TexturePerturbation>); parseName<TexturePerturbation>() reads it back.
std::string toString(TexturePerturbation kind);

//! The ViT-VS draw's distributions (the defaults are the protocol's).
struct TexturePerturbationRanges
{
  double eraseProbability = 0.5; //!< chance that a rectangle is erased
  double eraseMinArea = 0.02;    //!< smallest erased fraction of the texture's area
  double eraseMaxArea = 0.33;    //!< largest erased fraction
  double eraseMinAspect = 0.3;   //!< height / width of the rectangle, log-uniform between this ...
  double eraseMaxAspect = 3.3;   //!< ... and this
  double brightnessMin = 0.4;    //!< every channel times U[brightnessMin, brightnessMax], clamped
  double brightnessMax = 1.6;    //!< see brightnessMin
  double contrastMin = 0.6;      //!< deviation from the mean grey times U[contrastMin, contrastMax], clamped
  double contrastMax = 1.4;      //!< see contrastMin
  double noiseSigma = 0.05;      //!< static Gaussian noise, std as a fraction of full scale (255), clamped
};

//! What one draw did, for logs and tests.
struct TexturePerturbationDraw
{
  bool erased = false;         //!< a rectangle was erased (filled black)
  cv::Rect erasedRect;         //!< which, texture pixels (empty when not erased)
  double erasedFraction = 0.0; //!< its area over the texture's
  double brightness = 1.0;     //!< the brightness factor applied (1 when not drawn)
  double contrast = 1.0;       //!< the contrast factor applied (1 when not drawn)
  double noiseSigma = 0.0;     //!< the noise std applied, grey levels (0 when not drawn)
};

/*!
  \brief Writes into \p out the texture \p clean (8-bit, 1 or 3 channels) perturbed by \p kind with the
  random stream of \p seed: the same seed and kind give the same texture on every machine (the
  factors and the rectangle come from std::mt19937_64 by bit arithmetic, the noise from cv::RNG).
  Each part draws from its own stream, so the ablation's parts alone are the very parts of Vitvs.

  Random erasing as torchvision's RandomErasing: with probability eraseProbability, up to ten tries
  of an area fraction uniform in [eraseMinArea, eraseMaxArea] and a log-uniform aspect ratio; the
  first rectangle that fits goes at a uniform position. Contrast is taken about the mean grey level
  of the image it is applied to (after the brightness), as torchvision's adjust_contrast.
  \throw siftvs::Exception InvalidArgument for an empty or non-8-bit texture or bad ranges.
*/
TexturePerturbationDraw perturbTexture(const cv::Mat &clean, TexturePerturbation kind, std::uint64_t seed, cv::Mat &out,
                                       const TexturePerturbationRanges &ranges = {});

} // namespace siftvs::experiments

#endif
