#pragma once
/// @file files.h
/// @brief Small file helpers shared by every layer.
#include <string>

namespace treward::io {

/// @brief Write @p content to @p path atomically: a temporary file in the same directory is
///        written, flushed and renamed over @p path, so readers see the old or the new file,
///        never a half-written one.
/// @throw std::runtime_error naming the path and the OS error when any step fails; the
///        destination is then untouched and the temporary file removed.
void writeFileAtomic(const std::string& path, const std::string& content);

/// @brief Read a whole file.
/// @throw std::runtime_error naming the path when it cannot be read.
std::string readFile(const std::string& path);

/// @brief Create a directory and its parents (like mkdir -p).
/// @throw std::runtime_error naming the path on failure.
void makeDirectories(const std::string& path);

/// Whether @p path names a file (or directory) this process can open for reading.
bool fileExists(const std::string& path);

/// @brief Whether @p path is a regular file (not a directory).
bool isRegularFile(const std::string& path);

/// @brief @p path made absolute against the working directory (as is when it already is).
std::string absolutePath(const std::string& path);

}  // namespace treward::io
