#pragma once
// A logger passed by reference to whoever needs it (no global). The sink defaults to stderr.
#include <functional>
#include <string>
#include <string_view>

namespace tessera {

enum class LogLevel { Debug, Info, Warning, Error };

class Logger {
public:
    using Sink = std::function<void(LogLevel, std::string_view)>;

    Logger();
    explicit Logger(Sink sink, LogLevel minimum = LogLevel::Info);

    void setMinimum(LogLevel level) { mMinimum = level; }
    void setSink(Sink sink) { mSink = std::move(sink); }
    void log(LogLevel level, std::string_view message) const;
    void debug(std::string_view m) const { log(LogLevel::Debug, m); }
    void info(std::string_view m) const { log(LogLevel::Info, m); }
    void warning(std::string_view m) const { log(LogLevel::Warning, m); }
    void error(std::string_view m) const { log(LogLevel::Error, m); }

private:
    Sink mSink;
    LogLevel mMinimum = LogLevel::Info;
};

}  // namespace tessera
