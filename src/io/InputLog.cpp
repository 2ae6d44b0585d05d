#include "io/InputLog.hpp"

#include <algorithm>

namespace moorfarm::io {

namespace {
thread_local InputLog* current = nullptr;
}

InputLog::InputLog() : below_(current) { current = this; }

InputLog::~InputLog() { current = below_; }

void InputLog::record(const std::string& path) {
  for (InputLog* log = current; log; log = log->below_)
    if (std::find(log->files_.begin(), log->files_.end(), path) == log->files_.end()) log->files_.push_back(path);
}

}  // namespace moorfarm::io
