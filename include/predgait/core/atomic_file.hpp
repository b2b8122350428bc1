#pragma once
// Files are written whole or not at all: content goes to a temporary file in
// the destination's folder, which is then renamed over the destination.
#include <string>

namespace predgait {

/// Writes `content` to `path` atomically; throws predgait::Error (naming the
/// path) if the folder is not writable. The destination is never left half
/// written, and an existing file is replaced only once the new one is complete.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Reads a whole regular file; throws predgait::Error naming the path if it
/// is unreadable or not a regular file (a FIFO, a device or a socket would
/// block the reader or never end: refused before anything is read).
std::string readFile(const std::string& path);

/// Reads an input file (a model, a problem, a table): like readFile, but a
/// folder, a file that is not regular or an unreadable file is an
/// InputError "PATH: reason" ("is a directory, not a <kind>" for a folder).
/// Every such format is text, so a NUL byte is refused with its line (JSON
/// and XML parsers stop at one and would ignore everything after it).
std::string readInputFile(const std::string& path, const std::string& kind = "file");

/// readInputFile for a binary format (NUL bytes are data).
std::string readBinaryInputFile(const std::string& path, const std::string& kind);

}  // namespace predgait
