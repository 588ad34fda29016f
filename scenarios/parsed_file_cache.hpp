#pragma once
// A per-process memo of a parsed data file, for the files every scenario of a campaign names again (the plant
// calibration, the reduced plant): parsing them with yaml-cpp took 90 % of a campaign's up-front validation
// (about 20 ms per run). An entry is reused only while the file's bytes are those it was parsed from, so an
// edited file is read again; a file that fails to parse is never cached (its error is raised each time). Only the
// named file's bytes are compared: a file it refers to (the reduced plant's dynamics_file) is read with it.
#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <utility>

#include "core/input_file.hpp"

namespace stc::scenario {

template <class T>
class ParsedFileCache {
 public:
  /// load(path) parses the file; `param` names it in a read error. Thread-safe (campaign runs are built on
  /// several threads); the parse itself runs outside the lock.
  template <class Load>
  T get(const std::string& path, const std::string& param, Load&& load) {
    const std::string before = read_input_file(path, param, kYamlMaxBytes);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      const auto it = entries_.find(path);
      if (it != entries_.end() && it->second.first == before) return it->second.second;
    }
    T value = load(path);
    // Kept only when the file did not change while it was parsed (the bytes compared are the parsed ones).
    if (read_input_file(path, param, kYamlMaxBytes) == before) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (entries_.size() >= kMaxEntries) entries_.clear();
      entries_[path] = {before, value};
    }
    return value;
  }

 private:
  static constexpr std::size_t kMaxEntries = 16;
  std::mutex mutex_;
  std::map<std::string, std::pair<std::string, T>> entries_;
};

}  // namespace stc::scenario
