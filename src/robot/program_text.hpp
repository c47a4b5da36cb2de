// SPDX-License-Identifier: Apache-2.0
// Text that reaches a robot program from an input (part, tool and product names, dates) is
// reduced here to what the dialect can hold as data: no line break, no control character, no
// byte a controller's character set lacks, comments wrapped to the controller's length.
#pragma once

#include <string>
#include <vector>

namespace asmplan {

// Printable ASCII only (0x20-0x7E); every other byte, a line break included, becomes '?'.
std::string printable_ascii(const std::string& text);

// A comment as lines of at most `width` printable ASCII characters, broken at spaces where it
// can be (an INFORM comment holds 32 characters).
std::vector<std::string> wrap_comment(const std::string& text, std::size_t width);

inline constexpr std::size_t inform_comment_width = 32;
// KRL comments have no fixed limit; the editor of the KUKA smartPAD shows about 70 characters.
inline constexpr std::size_t krl_comment_width = 70;

// A job date is "YYYY/MM/DD HH:MM" with a real month, day, hour and minute; throws
// UsageError naming `field` otherwise.
void check_job_date(const std::string& date, const std::string& field = "date");

}  // namespace asmplan
