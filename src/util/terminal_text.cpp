// SPDX-License-Identifier: Apache-2.0
#include "util/terminal_text.hpp"

#include <fmt/format.h>

#include <sstream>

namespace asmplan {

ControlEscapingBuffer::~ControlEscapingBuffer() {
    flush_pending_as_bytes();
    target_->pubsync();
}

void ControlEscapingBuffer::flush_pending_as_bytes() {
    for (unsigned char b : pending_) emit(fmt::format("\\x{:02x}", b));
    pending_.clear();
    expected_ = 0;
}

void ControlEscapingBuffer::put(unsigned char c) {
    if (!pending_.empty()) {
        if (c >= 0x80 && c <= 0xBF) {
            pending_.push_back(static_cast<char>(c));
            if (pending_.size() < expected_) return;
            // Two bytes C2 80..C2 9F are the C1 controls; the rest of a complete sequence passes.
            const auto lead = static_cast<unsigned char>(pending_[0]);
            const auto next = static_cast<unsigned char>(pending_[1]);
            if (lead == 0xC2 && next <= 0x9F) emit(fmt::format("\\u00{:02x}", next));
            else emit(pending_);
            pending_.clear();
            expected_ = 0;
            return;
        }
        flush_pending_as_bytes();  // cut short: not UTF-8
    }
    if (c < 0x20 || c == 0x7F) {
        if (c == '\n' || c == '\t' || (c == '\r' && allow_carriage_return_))
            emit(std::string_view(reinterpret_cast<const char*>(&c), 1));
        else emit(fmt::format("\\x{:02x}", c));
        return;
    }
    if (c < 0x80) {
        const char ch = static_cast<char>(c);
        emit(std::string_view(&ch, 1));
        return;
    }
    // Well-formed lead bytes only (no overlong C0/C1, nothing beyond U+10FFFF).
    if (c >= 0xC2 && c <= 0xDF) expected_ = 2;
    else if (c >= 0xE0 && c <= 0xEF) expected_ = 3;
    else if (c >= 0xF0 && c <= 0xF4) expected_ = 4;
    else {
        emit(fmt::format("\\x{:02x}", c));
        return;
    }
    pending_.push_back(static_cast<char>(c));
}

ControlEscapingBuffer::int_type ControlEscapingBuffer::overflow(int_type c) {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    put(static_cast<unsigned char>(traits_type::to_char_type(c)));
    return c;
}

std::streamsize ControlEscapingBuffer::xsputn(const char* s, std::streamsize n) {
    // Runs of plain printable ASCII go through at once; the rest byte by byte.
    std::streamsize k = 0;
    while (k < n) {
        std::streamsize run = k;
        while (pending_.empty() && run < n) {
            const auto c = static_cast<unsigned char>(s[run]);
            if (c < 0x20 || c >= 0x7F) break;
            ++run;
        }
        if (run > k) {
            target_->sputn(s + k, run - k);
            k = run;
            continue;
        }
        put(static_cast<unsigned char>(s[k++]));
    }
    return n;
}

int ControlEscapingBuffer::sync() { return target_->pubsync(); }

std::string escape_controls(std::string_view text) {
    std::ostringstream out;
    {
        ControlEscapingStream safe(out, false);
        safe << text;
    }
    return out.str();
}

}  // namespace asmplan
