#pragma once
// Result<T>: a value or the diagnostics that explain why there is none. Warnings may accompany a value.
#include <optional>
#include <utility>

#include "tessera/core/assert.hpp"
#include "tessera/core/diagnostic.hpp"

namespace tessera {

template <typename T>
class Result {
public:
    Result(T value) : mValue(std::move(value)) {}  // NOLINT(google-explicit-constructor): ergonomic returns
    Result(T value, Diagnostics warnings) : mValue(std::move(value)), mDiagnostics(std::move(warnings)) {}
    Result(Diagnostics diagnostics) : mDiagnostics(std::move(diagnostics)) {  // NOLINT
        TESSERA_ASSERT(mDiagnostics.hasErrors());
    }

    static Result failure(SourcePos pos, std::string message) {
        Diagnostics d;
        d.error(std::move(pos), std::move(message));
        return Result(std::move(d));
    }

    [[nodiscard]] bool ok() const { return mValue.has_value(); }
    explicit operator bool() const { return ok(); }
    [[nodiscard]] T& value() {
        TESSERA_ASSERT(ok());
        return *mValue;
    }
    [[nodiscard]] const T& value() const {
        TESSERA_ASSERT(ok());
        return *mValue;
    }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() { return value(); }
    [[nodiscard]] T take() {
        TESSERA_ASSERT(ok());
        return std::move(*mValue);
    }
    [[nodiscard]] const Diagnostics& diagnostics() const { return mDiagnostics; }
    [[nodiscard]] Diagnostics& diagnostics() { return mDiagnostics; }

private:
    std::optional<T> mValue;
    Diagnostics mDiagnostics;
};

}  // namespace tessera
