// SPDX-License-Identifier: Apache-2.0
#include "planning/program_check.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <set>

#include "io/workcell_json.hpp"
#include "util/errors.hpp"
#include "robot/jbi_arm_check.hpp"
#include "robot/jbi_reader.hpp"
#include "robot/krl_reader.hpp"
#include "robot/urscript_reader.hpp"

namespace asmplan {

namespace {

std::string listed(const std::vector<std::string>& names) {
    return names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ","));
}

ProgramCheck check_inform(const ProgramCheckRequest& request) {
    ProgramCheck check{"inform", {}};
    const std::vector<JbiJob> jobs = read_jbi_job_set(request.path);
    if (!request.workcell.empty()) {
        const Workcell cell = read_workcell_file(request.workcell);
        const int checked = check_jbi_against_arm(jobs.front(), cell, request.path);
        check.files.push_back({request.path, fmt::format("{} robot positions reachable by the {} in the configuration written", checked,
                                                         cell.arm->name)});
    }
    for (std::size_t k = 0; k < jobs.size(); ++k) {
        const JbiJob& job = jobs[k];
        const std::string file =
            k == 0 ? request.path : (std::filesystem::path(request.path).parent_path() / (job.name + ".JBI")).string();
        const std::set<std::string> called(job.calls.begin(), job.calls.end());
        check.files.push_back({file, fmt::format("job {}, {} robot and {} station positions, {} instructions, calls {}", job.name,
                                                 job.robot_positions, job.station_positions, job.instructions.size(),
                                                 listed({called.begin(), called.end()}))});
    }
    return check;
}

ProgramCheck check_krl(const ProgramCheckRequest& request, const std::string& ext) {
    // A module and its data list are checked as the pair the controller loads, from either file.
    std::filesystem::path src(request.path);
    if (ext == ".dat" || ext == ".DAT") src.replace_extension(ext == ".dat" ? ".src" : ".SRC");
    const KrlModule module = read_krl_file(src.string());
    return {"krl",
            {{src.string(), fmt::format("module {} with its .dat, {} points, {} PTP and {} LIN, {} external axes, {} tool frames set, "
                                        "subprograms {}",
                                        module.name, module.points.size(), module.ptp, module.lin, module.external_axes,
                                        module.tools.size(), listed(module.subprograms))}}};
}

ProgramCheck check_urscript(const ProgramCheckRequest& request) {
    const UrScriptProgram program = read_urscript_file(request.path);
    return {"urscript",
            {{request.path, fmt::format("program {}, {} movej ({} to joint angles) and {} movel, {} TCP and {} payload settings, "
                                        "functions {}",
                                        program.name, program.movej, program.joint_targets, program.movel, program.tcp_sets,
                                        program.payload_sets, listed(program.functions))}}};
}

}  // namespace

ProgramCheck check_program(const ProgramCheckRequest& request) {
    const std::string ext = std::filesystem::path(request.path).extension().string();
    const bool inform = ext == ".JBI" || ext == ".jbi";
    if (!request.workcell.empty() && !inform)
        throw RequestError(FieldMessage({fmt::format("{}: ", request.path), FieldName{"workcell"},
                                         fmt::format(" checks INFORM jobs against the cell's arm; a {} file carries its joints or "
                                                     "configurations itself",
                                                     ext)}));
    if (inform) return check_inform(request);
    if (ext == ".src" || ext == ".SRC" || ext == ".dat" || ext == ".DAT") return check_krl(request, ext);
    if (ext == ".script") return check_urscript(request);
    throw UsageError(fmt::format("{}: a program check reads INFORM jobs (.JBI), KRL modules (.src with its .dat) and URScript programs "
                                 "(.script); '{}' is none of them",
                                 request.path, ext));
}

nlohmann::json to_json(const ProgramCheck& check) {
    nlohmann::json files = nlohmann::json::array();
    for (const auto& f : check.files) files.push_back({{"file", f.file}, {"summary", f.summary}});
    return {{"dialect", check.dialect}, {"ok", true}, {"files", files}};
}

}  // namespace asmplan
