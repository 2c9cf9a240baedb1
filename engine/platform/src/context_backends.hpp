#pragma once
// Backend constructors, private to the module.
#include "tessera/platform/context.hpp"

namespace tessera::platform::detail {
Result<std::unique_ptr<Context>> createEglContext(const HeadlessOptions& options, const Logger& logger);
Result<std::unique_ptr<Context>> createOsMesaContext(const HeadlessOptions& options, const Logger& logger);
}  // namespace tessera::platform::detail
