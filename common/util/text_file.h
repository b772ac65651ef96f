// A whole file read or written at once, with errors that name the file.
#pragma once

#include <filesystem>
#include <string>

namespace sda {

// The file's bytes; throws std::runtime_error "PATH: cannot be read".
std::string read_text_file(const std::filesystem::path& path);
// Replaces the file with `text`; throws std::runtime_error "PATH: cannot be written".
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace sda
