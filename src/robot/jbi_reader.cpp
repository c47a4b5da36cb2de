// SPDX-License-Identifier: Apache-2.0
#include "robot/jbi_reader.hpp"
#include "robot/yaskawa_type.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <functional>
#include <map>
#include <array>
#include <regex>
#include <set>
#include <sstream>

#include "util/file.hpp"
#include "util/errors.hpp"
#include "robot/program_text.hpp"
#include "robot/program_writer.hpp"

namespace asmplan {

std::vector<std::string> JbiJob::operations() const {
    std::vector<std::string> out;
    for (const auto& i : instructions)
        if (i.op != "'") out.push_back(i.text);
    return out;
}

namespace {

class Checker {
public:
    Checker(const std::string& text, std::string source) : source_(std::move(source)) {
        std::size_t start = 0;
        int line = 1;
        while (start < text.size()) {
            const std::size_t end = text.find('\n', start);
            if (end == std::string::npos) fail(line, "the last line does not end with CR LF");
            if (end == start || text[end - 1] != '\r') fail(line, "line does not end with CR LF");
            // Before any pattern is matched against it: no job line of the writer is this long.
            if (end - 1 - start > max_line) fail(line, fmt::format("line is longer than {} characters", max_line));
            lines_.push_back(text.substr(start, end - 1 - start));
            start = end + 1;
            ++line;
        }
        if (lines_.empty()) fail(1, "empty file");
    }

    static constexpr std::size_t max_line = 256;

    [[noreturn]] void fail(int line, const std::string& message) const {
        throw ValidationError(fmt::format("{}:{}: {}", source_, line, printable_ascii(message)));
    }

    bool done() const { return pos_ >= lines_.size(); }
    int line() const { return static_cast<int>(pos_) + 1; }
    const std::string& peek() const {
        static const std::string end_of_file = "<end of file>";
        return done() ? end_of_file : lines_[pos_];
    }
    std::string take() { return lines_[pos_++]; }

    std::string expect_prefix(const std::string& prefix) {
        if (done() || peek().rfind(prefix, 0) != 0)
            fail(line(), fmt::format("expected '{}', found '{}'", prefix, peek()));
        return take().substr(prefix.size());
    }

private:
    std::string source_;
    std::vector<std::string> lines_;
    std::size_t pos_ = 0;
};

double number_after(Checker& c, int line, const std::string& text, const std::string& key) {
    const auto at = text.find(key);
    if (at == std::string::npos) return -1;
    try {
        return std::stod(text.substr(at + key.size()));
    } catch (const std::exception&) {
        c.fail(line, fmt::format("'{}' is not followed by a number", key));
    }
}

void check_range(Checker& c, int line, double v, const std::string& key, double low, double high) {
    if (v < low - 1e-9 || v > high + 1e-9) c.fail(line, fmt::format("{}{} is out of range [{}, {}]", key, v, low, high));
}

// Reads "PREFIXnnnnn=..." lines, checking that they are numbered first, first + 1, ... without
// gaps; returns how many.
int positions(Checker& c, const std::string& prefix, std::set<std::string>& defined, int first = 0,
              const std::string& values = ".+", std::vector<std::array<double, 6>>* numbers = nullptr) {
    int count = first;
    const std::regex pattern(prefix + "([0-9]{5})=(" + values + ")");
    std::smatch m;
    while (!c.done() && std::regex_match(c.peek(), m, pattern)) {
        if (std::stoi(m[1]) != count)
            c.fail(c.line(), fmt::format("position {}{} where {}{:05d} was expected (numbered without gaps)", prefix, m[1].str(),
                                         prefix, count));
        if (numbers) {
            std::array<double, 6> v{};
            std::stringstream fields(m[2].str());
            std::string field;
            for (std::size_t k = 0; k < 6 && std::getline(fields, field, ','); ++k) v[k] = std::stod(field);
            numbers->push_back(v);
        }
        defined.insert(prefix + m[1].str());
        c.take();
        ++count;
    }
    return count - first;
}

}  // namespace

JbiJob read_jbi(const std::string& text, const std::string& source) {
    Checker c(text, source);
    JbiJob job;
    c.expect_prefix("/JOB");
    job.name = c.expect_prefix("//NAME ");
    if (!valid_job_name(job.name)) c.fail(2, fmt::format("job name '{}' is not A-Z, 0-9, _ of at most 8 characters", job.name));
    c.expect_prefix("//POS");
    const int npos_line = c.line();
    const std::string npos = c.expect_prefix("///NPOS ");
    std::smatch m;
    static const std::regex npos_counts("([0-9]+),([0-9]+),([0-9]+),([0-9]+),([0-9]+),([0-9]+)");
    if (!std::regex_match(npos, m, npos_counts))
        c.fail(npos_line, "///NPOS needs six counts C,BC,EC,P,BP,EX");
    int counts[6];
    for (int k = 0; k < 6; ++k) {
        const std::string digits = m[k + 1].str();
        // Position variables are numbered with five digits: at most 100000 of each kind.
        if (digits.size() > 6 || std::stol(digits) > 100000) c.fail(npos_line, fmt::format("///NPOS count {} is out of range", digits));
        counts[k] = static_cast<int>(std::stol(digits));
    }
    const int declared_c = counts[0], declared_ec = counts[2];
    if (counts[1] || counts[3] || counts[4] || counts[5]) c.fail(npos_line, "only robot (C) and station (EC) positions are supported");
    std::set<std::string> defined;
    int current_tool = 0;
    // "///TOOL n" heads each run of positions taught with tool file n (0-63).
    auto tool_line = [&]() {
        const int line = c.line();
        static const std::regex tool("///TOOL ([0-9]{1,2})");
        std::smatch t;
        const std::string text_line = c.take();
        if (!std::regex_match(text_line, t, tool) || std::stoi(t[1]) > 63) c.fail(line, fmt::format("'{}' is not ///TOOL 0..63", text_line));
        job.tools.insert(std::stoi(t[1]));
        current_tool = std::stoi(t[1]);
    };
    // ///RCONF l,m,n,o,p,q,r1..r18: the manipulator type of the Cartesian positions after it.
    std::array<int, 6> rconf{};
    auto rconf_line = [&]() {
        const int line = c.line();
        const std::string fields = c.expect_prefix("///RCONF ");
        static const std::regex pattern("[01](,[01]){" + std::to_string(rconf_field_count - 1) + "}");
        if (!std::regex_match(fields, pattern))
            c.fail(line, fmt::format("///RCONF needs the {} fields of YRC1000 and DX200 jobs (flip, arm, front/rear, R, T, S and 18 "
                                     "unused), each 0 or 1",
                                     rconf_field_count));
        for (std::size_t k = 0; k < 6; ++k) rconf[k] = fields[2 * k] - '0';
    };
    // Pulse positions are six whole pulse counts (S, L, U, R, B, T) of at most 9 digits;
    // Cartesian ones X, Y, Z (mm) and Rx, Ry, Rz (degrees).
    const std::string pulses = "-?[0-9]{1,9}(,-?[0-9]{1,9}){5}";
    const std::string number = "-?[0-9]{1,6}(\\.[0-9]{1,4})?";
    const std::string cartesian = number + "(," + number + "){5}";
    if (c.peek().rfind("///TOOL", 0) == 0) {
        tool_line();
        if (c.peek() == "///POSTYPE PULSE") {
            c.take();
            c.expect_prefix("///PULSE");
            job.robot_pulse = true;
        } else {
            c.expect_prefix("///POSTYPE ROBOT");
            c.expect_prefix("///RECTAN");
            rconf_line();
        }
        const std::string values = job.robot_pulse ? pulses : cartesian;
        // Runs of positions, each headed by the ///TOOL they are taught with or the ///RCONF they mean.
        bool headed = true;  // a header read that no position has followed yet
        while (true) {
            const int before = job.robot_positions;
            std::set<std::string> more;
            const int added = positions(c, "C", more, before, values, &job.robot_values);
            job.robot_tool_numbers.insert(job.robot_tool_numbers.end(), static_cast<std::size_t>(added), current_tool);
            defined.insert(more.begin(), more.end());
            job.robot_positions += added;
            for (int k = 0; k < added && !job.robot_pulse; ++k) job.robot_types.push_back(rconf);
            static const std::regex robot_position_start("^C[0-9]{5}=");
            if (!c.done() && std::regex_search(c.peek(), robot_position_start))
                c.fail(c.line(), job.robot_pulse ? "a pulse position is six whole pulse counts S,L,U,R,B,T"
                                                 : "a Cartesian position is X,Y,Z (mm) and Rx,Ry,Rz (degrees)");
            if (added > 0) headed = false;
            if (c.peek().rfind("///TOOL", 0) == 0) {
                tool_line();
            } else if (c.peek().rfind("///RCONF", 0) == 0 && !job.robot_pulse) {
                rconf_line();
            } else {
                if (headed) c.fail(c.line(), "a ///TOOL or ///RCONF line heads no position");
                break;
            }
            headed = true;
        }
    }
    if (c.peek() == "///POSTYPE PULSE") {
        c.take();
        c.expect_prefix("///PULSE");
        // The positioner's two axes, in whole pulses.
        job.station_positions = positions(c, "EC", defined, 0, "-?[0-9]{1,9},-?[0-9]{1,9}");
        static const std::regex station_position_start("^EC[0-9]{5}=");
        if (!c.done() && std::regex_search(c.peek(), station_position_start))
            c.fail(c.line(), "a station position is the positioner's two axes in whole pulses");
    }
    if (job.robot_positions != declared_c)
        c.fail(npos_line, fmt::format("///NPOS declares {} C positions; {} are present", declared_c, job.robot_positions));
    if (job.station_positions != declared_ec)
        c.fail(npos_line, fmt::format("///NPOS declares {} EC positions; {} are present", declared_ec, job.station_positions));
    c.expect_prefix("//INST");
    {
        const int line = c.line();
        const std::string date = c.expect_prefix("///DATE ");
        try {
            check_job_date(date, "///DATE");
        } catch (const InputError& e) {
            c.fail(line, e.what());
        }
    }
    const int attr_line = c.line();
    const std::string attributes = c.expect_prefix("///ATTR ");
    if (attributes != "SC,RW" && attributes != "SC,RW,RJ")
        c.fail(attr_line, fmt::format("///ATTR {}: asmplan writes SC,RW (a standard job) or SC,RW,RJ (a relative one)", attributes));
    job.relative = attributes == "SC,RW,RJ";
    if (c.peek().rfind("////FRAME ", 0) == 0) {
        const int line = c.line();
        job.frame = c.take().substr(10);
        static const std::regex frames("BASE|ROBOT|USER [0-9]{1,2}");
        if (!std::regex_match(job.frame, frames))
            c.fail(line, fmt::format("'{}' is not a frame of a relative job (BASE, ROBOT or USER n)", job.frame));
        if (!job.relative) c.fail(line, "////FRAME in a job that is not relative (///ATTR without RJ)");
    }
    if (job.relative && job.frame.empty()) c.fail(attr_line, "a relative job (RJ) names its frame (////FRAME)");
    if (job.relative && job.robot_pulse) c.fail(attr_line, "a relative job (RJ) holds Cartesian positions, not pulses");
    if (job.robot_positions && !job.robot_pulse && !job.relative)
        c.fail(attr_line, "Cartesian positions in a standard job: the controller converts them to pulses with a configuration it "
                          "chooses; asmplan writes them as a relative job (RJ)");
    if (c.peek() != "///GROUP1 RB1") c.fail(c.line(), fmt::format("expected '///GROUP1 RB1' (the robot), found '{}'", c.peek()));
    c.take();
    if (c.peek().rfind("///GROUP2", 0) == 0) {
        if (c.peek() != "///GROUP2 ST1") c.fail(c.line(), fmt::format("expected '///GROUP2 ST1' (the positioner), found '{}'", c.peek()));
        c.take();
        job.station_group = true;
    }
    if (job.station_positions && !job.station_group) c.fail(c.line(), "station positions without ///GROUP2");
    if (job.station_group && job.station_positions != job.robot_positions)
        c.fail(npos_line, fmt::format("a job of two groups pairs its positions: {} C and {} EC", job.robot_positions, job.station_positions));
    if (c.peek() != "NOP") c.fail(c.line(), fmt::format("expected NOP, found '{}'", c.peek()));
    bool ended = false;
    static const std::regex reference("\\b(E?C[0-9]{5})\\b");
    while (!c.done()) {
        const int line = c.line();
        const std::string text_line = c.take();
        JbiInstruction ins{line, text_line, ""};
        if (!text_line.empty() && text_line[0] == '\'') {
            ins.op = "'";
            if (text_line.size() - 1 > inform_comment_width)
                c.fail(line, fmt::format("comment of {} characters; a comment holds at most {}", text_line.size() - 1, inform_comment_width));
            if (printable_ascii(text_line) != text_line) c.fail(line, "comment holds a character outside printable ASCII");
        } else {
            if (printable_ascii(text_line) != text_line) c.fail(line, "instruction holds a character outside printable ASCII");
            ins.op = text_line.substr(0, text_line.find(' '));
            for (auto it = std::sregex_iterator(text_line.begin(), text_line.end(), reference); it != std::sregex_iterator(); ++it)
                if (!defined.count((*it)[1].str())) c.fail(line, fmt::format("position {} is not defined", (*it)[1].str()));
            if (job.station_group && (ins.op == "MOVJ" || ins.op == "MOVL")) {
                // Both groups in every move, their positions paired one to one.
                static const std::regex paired("MOV[JL] C([0-9]{5}) V[J]?=[0-9.]+( PL=[0-9])? \\+MOVJ EC([0-9]{5}) VJ=[0-9.]+( PL=[0-9])?");
                std::smatch pm;
                if (!std::regex_match(text_line, pm, paired))
                    c.fail(line, "a job of two groups moves both in every move: 'MOVJ|MOVL C.. .. +MOVJ EC.. VJ=..'");
                if (pm[1].str() != pm[3].str())
                    c.fail(line, fmt::format("C{} is paired with EC{}; the two groups' positions pair one to one", pm[1].str(), pm[3].str()));
            }
            if (ins.op == "MOVJ") {
                const double vj = number_after(c, line, text_line, "VJ=");
                if (vj < 0) c.fail(line, "MOVJ needs VJ=");
                check_range(c, line, vj, "VJ=", 0.01, 100.0);
            } else if (ins.op == "MOVL") {
                const double v = number_after(c, line, text_line, " V=");
                if (v < 0) c.fail(line, "MOVL needs V=");
                check_range(c, line, v, "V=", 0.1, 9999.9);
            } else if (ins.op == "TIMER") {
                const double t = number_after(c, line, text_line, "T=");
                if (t < 0) c.fail(line, "TIMER needs T=");
                check_range(c, line, t, "T=", 0.01, 655.35);
            } else if (ins.op == "CALL") {
                if (text_line.rfind("CALL JOB:", 0) != 0) c.fail(line, "CALL needs JOB:NAME");
                const std::string target = text_line.substr(9, text_line.find(' ', 9) == std::string::npos ? std::string::npos : text_line.find(' ', 9) - 9);
                if (!valid_job_name(target)) c.fail(line, fmt::format("called job name '{}' is not valid", target));
                job.calls.push_back(target);
            } else if (ins.op == "END") {
                ended = true;
            } else if (ins.op == "DOUT") {
                static const std::regex dout("DOUT OT#\\(([0-9]{1,4})\\) (ON|OFF)");
                std::smatch d;
                if (!std::regex_match(text_line, d, dout) || std::stoi(d[1]) < 1 || std::stoi(d[1]) > 4096)
                    c.fail(line, fmt::format("'{}' is not DOUT OT#(1..4096) ON|OFF", text_line));
            } else if (ins.op != "NOP") {
                c.fail(line, fmt::format("instruction '{}' is not one asmplan writes (NOP, MOVJ, MOVL, CALL, TIMER, DOUT, END, comments)", ins.op));
            }
            // The whole line, not only its first word: nothing may follow what the writer emits.
            static const std::regex emitted(
                "NOP|END|(MOVJ C[0-9]{5} VJ=[0-9]+(\\.[0-9]+)?( PL=[0-9])?|MOVL C[0-9]{5} V=[0-9]+(\\.[0-9]+)?( PL=[0-9])?)"
                "( \\+MOVJ EC[0-9]{5} VJ=[0-9]+(\\.[0-9]+)?( PL=[0-9])?)?|"
                "CALL JOB:[A-Z0-9_]{1,8}|TIMER T=[0-9]+(\\.[0-9]+)?|DOUT OT#\\([0-9]{1,4}\\) (ON|OFF)");
            if (!std::regex_match(text_line, emitted)) c.fail(line, fmt::format("'{}' is not an instruction asmplan writes", text_line));
            const double pl = number_after(c, line, text_line, "PL=");
            if (pl >= 0) check_range(c, line, pl, "PL=", 0, 8);
        }
        job.instructions.push_back(ins);
        if (ended) break;
    }
    if (!ended) c.fail(c.line(), "the job has no END");
    if (!c.done()) c.fail(c.line(), "text after END");
    return job;
}

JbiJob read_jbi_file(const std::string& path) { return read_jbi(read_text_file(path), path); }

std::vector<JbiJob> read_jbi_job_set(const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(path).parent_path();
    std::vector<JbiJob> jobs;
    std::map<std::string, int> state;  // 1: being read (its calls not done), 2: done
    // Depth first with a stack of its own, not the call stack: a chain of 30,000 jobs is read, not
    // overflowed. Each frame is a job read and the index of its next call.
    struct Frame {
        std::size_t job;
        std::size_t next_call = 0;
        std::string file;
    };
    std::vector<Frame> stack;
    auto open = [&](const std::string& file, const std::string& caller) {
        std::error_code ec;
        if (!caller.empty() && !fs::is_regular_file(file, ec))
            throw ValidationError(fmt::format("{}: calls job {} but {} is not beside it", caller, fs::path(file).stem().string(), file));
        JbiJob job = read_jbi_file(file);
        const std::string stem = fs::path(file).stem().string();
        if (job.name != stem)
            throw ValidationError(fmt::format("{}: //NAME {} differs from the file's name {}: the controller loads a job by its name", file,
                                              job.name, stem));
        state[job.name] = 1;
        jobs.push_back(std::move(job));
        stack.push_back({jobs.size() - 1, 0, file});
    };
    open(path, "");
    while (!stack.empty()) {
        Frame& top = stack.back();
        const JbiJob& job = jobs[top.job];
        if (top.next_call == job.calls.size()) {
            state[job.name] = 2;
            stack.pop_back();
            continue;
        }
        const std::string called = job.calls[top.next_call++];
        const auto it = state.find(called);
        if (it != state.end() && it->second == 1)
            throw ValidationError(fmt::format("{}: calls job {}, which is still running: a call cycle", top.file, called));
        if (it != state.end()) continue;
        const std::string caller = top.file;
        open((dir / (called + ".JBI")).string(), caller);
    }
    return jobs;
}

}  // namespace asmplan
