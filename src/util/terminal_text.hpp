// SPDX-License-Identifier: Apache-2.0
// Text on its way to a terminal: names and messages from input files may hold control characters
// (ESC and OSC sequences that recolour, retitle or rewrite a terminal, a carriage return that
// overwrites a line). A stream through ControlEscapingBuffer shows each one as visible text
// instead: a C0 control or DEL as \xHH, a C1 control (U+0080-U+009F, which some terminals read as
// ESC [) as \u00HH, a byte that is not well-formed UTF-8 as \xHH. Newlines and tabs pass, and a
// carriage return when the stream draws progress bars. JSON written through it stays valid JSON
// with the same strings: its control characters are already escaped, and \u00HH is its own
// escape of a C1 control.
#pragma once

#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>

namespace asmplan {

class ControlEscapingBuffer final : public std::streambuf {
public:
    ControlEscapingBuffer(std::streambuf* target, bool allow_carriage_return)
        : target_(target), allow_carriage_return_(allow_carriage_return) {}
    ~ControlEscapingBuffer() override;
    ControlEscapingBuffer(const ControlEscapingBuffer&) = delete;
    ControlEscapingBuffer& operator=(const ControlEscapingBuffer&) = delete;

protected:
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;
    int sync() override;

private:
    void put(unsigned char c);
    void flush_pending_as_bytes();
    void emit(std::string_view text) { target_->sputn(text.data(), static_cast<std::streamsize>(text.size())); }

    std::streambuf* target_;
    bool allow_carriage_return_;
    std::string pending_;       // an incomplete UTF-8 sequence
    std::size_t expected_ = 0;  // its length when complete
};

/// An ostream writing through a ControlEscapingBuffer onto `target`'s buffer.
class ControlEscapingStream final : public std::ostream {
public:
    ControlEscapingStream(std::ostream& target, bool allow_carriage_return)
        : std::ostream(nullptr), buffer_(target.rdbuf(), allow_carriage_return) {
        rdbuf(&buffer_);
    }

private:
    ControlEscapingBuffer buffer_;
};

/// The same escaping on a string.
std::string escape_controls(std::string_view text);

}  // namespace asmplan
