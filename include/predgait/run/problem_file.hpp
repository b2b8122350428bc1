#pragma once
// Problem files (docs/problem-file.md): the JSON text a user writes, read
// into the GaitRun it states. Every setting is checked here, at the
// boundary; errors name the file and the key.
#include <string>

#include "predgait/run/gait_run.hpp"

namespace predgait::run {

/// Reads a problem file (JSON); relative paths in it are relative to the
/// file's folder (shipped model names are found too). Throws InputError
/// naming the file and the key on bad content, before any solving.
GaitRun readProblemFile(const std::string& path);
/// The same for a problem's text: errors name `source`, relative paths are
/// relative to `folder` (a study's runs, composed in memory: study_file.hpp).
GaitRun readProblemText(const std::string& text, const std::string& source, const std::string& folder);
/// The problem's text with its relative paths (model, initial_guess) made
/// absolute against `folder`, so it means the same written anywhere. Errors
/// (broken JSON, duplicate keys) name `source`.
std::string problemWithAbsolutePaths(const std::string& text, const std::string& source, const std::string& folder);

}  // namespace predgait::run
