#include "tessera/core/log.hpp"

#include <cstdio>

namespace tessera {

namespace {
const char* levelName(LogLevel level) {
    switch (level) {
        case LogLevel::Debug: return "debug";
        case LogLevel::Info: return "info";
        case LogLevel::Warning: return "warning";
        case LogLevel::Error: return "error";
    }
    return "info";
}
}  // namespace

Logger::Logger()
    : mSink([](LogLevel level, std::string_view message) {
          std::fprintf(stderr, "[%s] %.*s\n", levelName(level), static_cast<int>(message.size()), message.data());
      }) {}

Logger::Logger(Sink sink, LogLevel minimum) : mSink(std::move(sink)), mMinimum(minimum) {}

void Logger::log(LogLevel level, std::string_view message) const {
    if (level < mMinimum || !mSink) return;
    mSink(level, message);
}

}  // namespace tessera
