#include "predgait/core/strict_json.hpp"

#include <algorithm>
#include <set>
#include <vector>

#include "predgait/core/error.hpp"

namespace predgait {

using nlohmann::json;

json parseStrictJson(const std::string& file, const std::string& text) {
  // Where the parser is, as a key path ("mesh.intervals", "ipopt.tol",
  // "midline_goals[1].weight"), kept by the parser callback so that errors
  // the parser raises without a position (a number overflowing a double)
  // and duplicate keys (which nlohmann would silently let the last win) are
  // reported with the key.
  struct Frame {
    bool array = false;
    int index = 0;
    std::string key;
    std::set<std::string> keys;
  };
  std::vector<Frame> frames;
  auto where = [&frames] {
    std::string p;
    for (const Frame& f : frames) {
      if (f.array) p += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  };
  auto completed = [&frames] {
    if (!frames.empty() && frames.back().array) ++frames.back().index;
  };
  struct Duplicate {
    std::string path;
  };
  const json::parser_callback_t callback = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: frames.push_back({false, 0, "", {}}); break;
      case json::parse_event_t::array_start: frames.push_back({true, 0, "", {}}); break;
      case json::parse_event_t::key: {
        Frame& f = frames.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) throw Duplicate{where()};
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames.pop_back();
        completed();
        break;
      case json::parse_event_t::value: completed(); break;
    }
    return true;
  };
  json root;
  try {
    root = json::parse(text, callback);
  } catch (const Duplicate& d) {
    throw InputError({file, 0}, d.path.empty() ? "problem file" : "\"" + d.path + "\"",
                     "appears twice in one object (which one was meant?)");
  } catch (const json::parse_error& e) {
    // nlohmann reports a byte offset: turn it into a line.
    const size_t upto = std::min<size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + upto, '\n'));
    throw InputError({file, line}, "problem file", std::string("not valid JSON: ") + e.what());
  } catch (const json::exception& e) {
    // Number overflow (1e309): the value of the key being read.
    const std::string path = where();
    throw InputError({file, 0}, path.empty() ? "problem file" : "\"" + path + "\"",
                     std::string("not a usable value: ") + e.what());
  }
  if (!root.is_object()) throw InputError({file, 0}, "problem file", "the problem file must be a JSON object");
  return root;
}

}  // namespace predgait
