#pragma once
// The files a description is read from. A reader puts an InputLog on the stack; every file opened
// while it is there (the farm, its includes, time tables, a deck's curve files) is recorded, so a
// batch's digest covers what the farm depends on and not only the farm file itself.
#include <string>
#include <vector>

namespace moorfarm::io {

class InputLog {
 public:
  InputLog();  ///< becomes the current log of this thread until destroyed
  ~InputLog();
  InputLog(const InputLog&) = delete;
  InputLog& operator=(const InputLog&) = delete;

  /// Notes a file just read in the current log and every log below it (nothing when none).
  static void record(const std::string& path);
  /// The files recorded, in the order first read, each once.
  const std::vector<std::string>& files() const { return files_; }

 private:
  std::vector<std::string> files_;
  InputLog* below_;
};

}  // namespace moorfarm::io
