#pragma once
// Numbers in input and output text (model files, OpenSim files): read
// strictly and independently of the locale, written so that they read back
// exactly. Shared by every reader and writer of model files.
#include <string>
#include <string_view>
#include <vector>

namespace predgait::text {

bool isSpace(char c);
std::string_view trim(std::string_view s);
std::vector<std::string_view> splitWhitespace(std::string_view s);
bool startsWith(std::string_view s, std::string_view prefix);
bool endsWith(std::string_view s, std::string_view suffix);
/// "\"s\"", for messages.
std::string inQuotes(std::string_view s);
/// s with &, <, > and " replaced by their entities, for XML and HTML text
/// and attribute values.
std::string markupEscaped(std::string_view s);

enum class NumberStatus { Ok, NotANumber, NotFinite };

/// The whole token must be one decimal number (a leading '+' is allowed).
/// NotFinite: it reads as inf or nan, or overflows; `out` then holds the
/// infinity or nan where the token spelt one.
NumberStatus parseNumber(std::string_view token, double& out);

/// The shortest text that reads back as exactly `v` ("0.1", "1e-05", "3067776").
std::string formatNumber(double v);
/// formatNumber of each value, separated by single spaces ("0 -9.81 0").
std::string formatNumbers(const std::vector<double>& values);
/// Six significant digits, for messages.
std::string shortNumber(double v);

}  // namespace predgait::text
