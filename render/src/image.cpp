#include "visemelab/render/image.hpp"

#include <algorithm>

#include <unistd.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include <OpenImageIO/imageio.h>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"

namespace vl::render {

void write_png_in_place(const std::filesystem::path& temp, const Image& image, int compression) {
  {
    auto out = OIIO::ImageOutput::create("png");
    if (!out) throw std::runtime_error("OpenImageIO has no PNG writer: " + OIIO::geterror());
    OIIO::ImageSpec spec(image.width_px, image.height_px, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", compression);
    if (!out->open(temp.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.rgb.data()) ||
        !out->close()) {
      const std::string error = out->geterror();
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
      throw std::runtime_error("cannot write " + temp.string() + ": " + error);
    }
  }
}

void write_png(const std::filesystem::path& path, const Image& image, int compression) {
  const std::filesystem::path temp =
      path.parent_path() / ("." + path.stem().string() + ".partial-" + std::to_string(::getpid()) + ".png");
  write_png_in_place(temp, image, compression);
  commit_file(temp, path);
}

Image read_png(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw InputError(path.string(), "cannot read picture: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  Image image(spec.width, spec.height);
  std::vector<std::uint8_t> all(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, all.data())) {
    throw InputError(path.string(), "cannot decode picture: " + in->geterror());
  }
  const int channels = spec.nchannels;
  for (std::size_t i = 0, n = static_cast<std::size_t>(spec.width) * spec.height; i < n; ++i) {
    for (int c = 0; c < 3; ++c) image.rgb[i * 3 + c] = all[i * channels + std::min(c, channels - 1)];
  }
  return image;
}

Image image_from(media::RgbFrameView view) {
  Image out(view.width, view.height);
  std::copy_n(view.pixels, out.rgb.size(), out.rgb.begin());
  return out;
}

double mean_abs_difference(const Image& a, const Image& b) {
  if (a.width_px != b.width_px || a.height_px != b.height_px || a.rgb.size() != b.rgb.size()) {
    throw std::invalid_argument("mean_abs_difference: pictures differ in size");
  }
  if (a.rgb.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return sum / static_cast<double>(a.rgb.size());
}

}  // namespace vl::render
