// What every harness asserts, besides running under ASan and UBSan: a broken promise aborts, so
// libFuzzer keeps the input as a finding and the replay test (replay_main.cpp) fails on it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::fuzz {

// Aborts with what was promised and the text that broke it.
[[noreturn]] inline void broken(const char* promise, std::string_view detail) {
    std::fprintf(stderr, "broken promise: %s\n  %.*s\n", promise, int(detail.size() > 500 ? 500 : detail.size()),
                 detail.data());
    std::abort();
}

inline void require(bool holds, const char* promise, std::string_view detail = {}) {
    if (!holds) broken(promise, detail);
}

// A message is one line a terminal shows as it is: no control byte (they are escaped) and no
// echoed value past a few hundred characters (each is cut at about 80).
inline void require_message(std::string_view message) {
    for (const char c : message)
        require(static_cast<unsigned char>(c) >= 0x20 && c != 0x7F, "a message has no control bytes", message);
    require(message.size() < 2000, "a message echoes no value whole", message);
}

inline void require_messages(const std::vector<std::string>& messages) {
    for (const std::string& message : messages) require_message(message);
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

}  // namespace shadelab::fuzz
