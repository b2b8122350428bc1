#pragma once
// The entries of a seam by name ({name, make} each: MTU models, study
// kinds), built-in ones first in the order listed, then any a program or a
// test adds. A seam lists its built-ins explicitly in one source file; there
// is no static self-registration (its order across files is unspecified).
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace predgait {

template <class Entry>
class NameRegistry {
public:
  using Factory = decltype(Entry::make);

  explicit NameRegistry(std::vector<Entry> builtIn) : entries_(std::move(builtIn)) {}

  /// Adds `entry`; the same entry again is a no-op. False (nothing added)
  /// if another factory has the name.
  bool add(const Entry& entry) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const Entry& known : entries_)
      if (known.name == entry.name) return known.make == entry.make;
    entries_.push_back(entry);
    return true;
  }

  std::vector<std::string> names() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }

  /// The factory registered under `name`, or nullptr.
  Factory find(const std::string& name) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const Entry& e : entries_)
      if (e.name == name) return e.make;
    return nullptr;
  }

private:
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
};

}  // namespace predgait
