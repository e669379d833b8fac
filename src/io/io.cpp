// SPDX-License-Identifier: Apache-2.0
// src/io/io.cpp — lanecast/io.hpp: thin wrappers over src/io/output_file and image_output.
//
// The internal writers throw the public error types already (output_file.hpp aliases them), so
// nothing is translated here; OutputFile holds the internal one behind a pointer.
#include "lanecast/io.hpp"

#include "src/io/image_output.hpp"
#include "src/io/output_file.hpp"

#include <utility>

namespace lanecast::io {

class OutputFileImpl {
public:
    explicit OutputFileImpl(std::string path) : file(std::move(path)) {}
    lanecast::OutputFile file;
};

OutputFile::OutputFile(std::string path) : impl_(std::make_unique<OutputFileImpl>(std::move(path))) {}
OutputFile::~OutputFile() = default;
OutputFile::OutputFile(OutputFile&&) noexcept = default;
OutputFile& OutputFile::operator=(OutputFile&&) noexcept = default;

void OutputFile::commit(std::string_view bytes) { impl_->file.commit(bytes); }
const std::string& OutputFile::path() const noexcept { return impl_->file.path(); }
bool OutputFile::same_file_as(const OutputFile& other) const { return impl_->file.same_file_as(other.impl_->file); }

void check_image_format(const std::string& path) { lanecast::check_image_format(path); }
void check_image_size(const std::string& path, int width, int height) { lanecast::check_image_size(path, width, height); }

std::vector<unsigned char> encode_image(const float* rgb, int width, int height, const std::string& path) {
    return lanecast::encode_image(rgb, width, height, path);
}

bool takes_srgb8(const std::string& path) { return lanecast::takes_srgb8(path); }

std::vector<unsigned char> encode_image_srgb8(const unsigned char* rgb8, int width, int height, const std::string& path) {
    return lanecast::encode_image_srgb8(rgb8, width, height, path);
}

void write_image(const float* rgb, int width, int height, const std::string& path) {
    lanecast::write_image(rgb, width, height, path);
}

}  // namespace lanecast::io
