// src/io/image_input.cpp — height maps read with OpenImageIO (see image_input.hpp).
#include "src/io/image_input.hpp"

#include "src/io/muted_stderr.hpp"

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <system_error>

namespace lanecast {

namespace {

// OpenImageIO's reason for a failure on one line (it chains the library's own lines with "\n").
std::string one_line(std::string why, const char* otherwise) {
    while (!why.empty() && why.back() == '\n') why.pop_back();
    for (std::size_t at = why.find('\n'); at != std::string::npos; at = why.find('\n', at)) why.replace(at, 1, "; ");
    return why.empty() ? std::string(otherwise) : why;
}

}  // namespace

ImageSize read_image_size(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw ImageInputError("no such image file");
    const MutedStderr muted;  // the image libraries' own prints (libpng); the reason comes from geterror()
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw ImageInputError(one_line(OIIO::geterror(), "cannot open the image"));
    const OIIO::ImageSpec& spec = in->spec();
    return {spec.width, spec.height, spec.nchannels};
}

HeightImage read_height_image(const std::string& path, int max_side) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw ImageInputError("no such image file");
    const MutedStderr muted;  // the image libraries' own prints (libpng); the reason comes from geterror()
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw ImageInputError(one_line(OIIO::geterror(), "cannot open the image"));
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width > max_side || spec.height > max_side)
        throw ImageInputError("the image is " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                              " pixels; a height map may have at most " + std::to_string(max_side) + " per side");
    const int channels = spec.nchannels;
    std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data())) {
        throw ImageInputError(one_line(in->geterror(), "cannot read the pixels"));
    }
    HeightImage out;
    out.width = spec.width;
    out.height = spec.height;
    out.values.resize(static_cast<std::size_t>(spec.width) * spec.height);
    for (std::size_t p = 0; p < out.values.size(); ++p) {
        const float* px = &pixels[p * channels];
        out.values[p] = channels >= 3 ? 0.2126 * px[0] + 0.7152 * px[1] + 0.0722 * px[2] : double(px[0]);
    }
    return out;
}

}  // namespace lanecast
