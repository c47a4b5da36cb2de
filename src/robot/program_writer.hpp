// SPDX-License-Identifier: Apache-2.0
// Robot program writers: one interface, a registry of dialects (INFORM for Yaskawa Motoman,
// URScript for Universal Robots). Each writes the same motion program.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "taskplan/motion.hpp"

namespace asmplan {

struct ProgramFile {
    std::string name;     // file name, e.g. PUNCHING.JBI
    std::string content;  // exact bytes (INFORM: CRLF line ends)
};

class ProgramWriter {
public:
    virtual ~ProgramWriter() = default;
    virtual std::vector<ProgramFile> write(const MotionProgram& program, const Workcell& cell,
                                           const std::string& date) const = 0;
};

struct DialectInfo {
    std::string id;
    std::string description;
    std::unique_ptr<ProgramWriter> (*factory)();
};

const std::vector<DialectInfo>& program_dialects();
// Throws UsageError listing the dialects.
std::unique_ptr<ProgramWriter> make_program_writer(const std::string& dialect);

// The dialect a program for `cell` is written in: `requested`, or when it is empty the first
// dialect the cell's arm speaks (its robot file's "dialects"), inform in a cell without an arm.
// A cell with an arm takes only its own dialects: joint targets, tool data and conventions of
// one controller mean nothing on another's. Throws ValidationError naming the arm, its
// controller and what it accepts.
std::string program_dialect_for(const Workcell& cell, const std::string& requested);

// What a routine (motion.hpp's routine::) does, the same in every dialect: switch the
// workcell's outputs and wait. A step with signal 0 is a wait of `seconds`.
struct RoutineStep {
    int signal = 0;  // the workcell's output number, from 1
    bool on = false;
    double seconds = 0;
};
std::map<std::string, std::vector<RoutineStep>> routine_steps(const Workcell& cell);

// The workcell's output signals with their field names, for a dialect to check its range.
struct OutputSignal {
    const char* field;
    int signal;
};
std::vector<OutputSignal> output_signals(const Workcell& cell);

// The controller's tool number of each tool a program holds: the workcell's
// tool_changer.numbers, else the next free number in the order the program first uses the
// tool; 0 for no tool. Throws ValidationError when a number is above the dialect's `highest`.
class ToolNumbering {
public:
    ToolNumbering(const Workcell& cell, int highest, std::string dialect);
    int number(const std::string& tool);

private:
    std::map<std::string, int> numbers_;
    std::set<int> taken_;
    int highest_;
    std::string dialect_;
};

// FNV-1a of a name: the digits that keep cut or shortened program names apart.
std::uint32_t name_hash(const std::string& name);

// An INFORM job name: upper case letters, digits and '_', at most 8 characters.
bool valid_job_name(const std::string& name);
// The main job name for a product: "punching_machine" -> "PUNCHING".
std::string job_name_for(const std::string& product);
// The job of a routine (motion.hpp's routine::) in the job set of main job `main_job`: unique
// to the product, so the routines of two products loaded on one controller never overwrite
// each other: "PUNCHING", OPENGRP -> "PUN1FOGR" (3 letters of the main job, 2 hex digits of its
// hash, a 3-letter routine code; a main job of at most 5 characters is used whole).
std::string routine_job_name(const std::string& main_job, const std::string& routine);

}  // namespace asmplan
