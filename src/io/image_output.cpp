// src/io/image_output.cpp — OpenImageIO output with temporary file + rename.
#include "src/io/image_output.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace lanecast {

namespace {

std::string extension_of(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

bool is_float_format(const std::string& ext) { return ext == ".exr" || ext == ".hdr" || ext == ".pfm"; }

float srgb_encode(float linear) noexcept {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace

bool image_format_supported(const std::string& path) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        (void)OIIO::geterror();
        return false;
    }
    return true;
}

void write_image(const Framebuffer& fb, const std::string& path) {
    const std::string ext = extension_of(path);
    const std::filesystem::path target(path);
    // Keep the extension last so OpenImageIO picks the same format for the temporary file.
    const std::filesystem::path tmp = target.parent_path() /
        (std::string(".") + target.stem().string() + ".tmp" + std::to_string(::getpid()) + target.extension().string());

    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw ImageError(path + ": error: cannot write images of this type: " + OIIO::geterror());

    const bool linear = is_float_format(ext);
    OIIO::ImageSpec spec(fb.width, fb.height, 3, linear ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
    if (ext == ".tif" || ext == ".tiff") spec.set_format(OIIO::TypeDesc::UINT16);
    spec.attribute("oiio:ColorSpace", linear ? "Linear" : "sRGB");
    spec.attribute("Software", "lanecast");

    std::vector<float> pixels(fb.rgb.size());
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        const float v = std::isfinite(fb.rgb[i]) ? fb.rgb[i] : 0.0f;
        pixels[i] = linear ? std::max(v, 0.0f) : srgb_encode(v);
    }

    auto fail = [&](const std::string& what) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw ImageError(path + ": error: " + what);
    };
    if (!out->open(tmp.string(), spec)) fail("cannot open for writing: " + out->geterror());
    if (!out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) fail("write failed: " + out->geterror());
    if (!out->close()) fail("close failed: " + out->geterror());
    out.reset();

    std::error_code ec;
    std::filesystem::rename(tmp, target, ec);
    if (ec) fail("cannot rename the temporary file into place: " + ec.message());
}

}  // namespace lanecast
