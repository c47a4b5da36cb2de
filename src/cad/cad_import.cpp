// SPDX-License-Identifier: Apache-2.0
#include "cad/cad_import.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>

#include "cad/contact.hpp"
#include "cad/support_stability.hpp"
#include "cad/shape_analysis.hpp"
#include "cad/sweep_interference.hpp"
#include "util/errors.hpp"

namespace asmplan {

bool cad_support_built() { return true; }

namespace {

Eigen::Vector3d vec(const Vec3& v) { return {v[0], v[1], v[2]}; }

Direction opposite(Direction d) { return all_directions[static_cast<std::size_t>(static_cast<int>(d) ^ 1)]; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Threaded joints: a nut's hole coaxial with another part's shaft of the same diameter, the
// shaft running through the hole.
std::vector<ThreadedJoint> find_threaded_joints(const CadAssembly& assembly, const std::vector<ShapeGuess>& guesses,
                                                double tolerance) {
    std::vector<ThreadedJoint> out;
    for (std::size_t k = 0; k < assembly.parts.size(); ++k) {
        const ShapeGuess& g = guesses[k];
        if (g.fastener != "nut" || !g.main_cylinder) continue;
        const CylinderFace& hole = assembly.parts[k].cylinders[static_cast<std::size_t>(*g.main_cylinder)];
        const Eigen::Vector3d axis = vec(hole.axis);
        int best = -1;
        double best_gap = 0;
        for (std::size_t s = 0; s < assembly.parts.size(); ++s) {
            if (s == k) continue;
            for (const CylinderFace& shaft : assembly.parts[s].cylinders) {
                if (shaft.hole || std::abs(vec(shaft.axis).dot(axis)) < 0.9999) continue;
                const double gap = std::abs(shaft.radius - hole.radius);
                if (gap > std::max(tolerance, 0.1 * hole.radius)) continue;
                Eigen::Vector3d offset = vec(shaft.origin) - vec(hole.origin);
                const double along = offset.dot(axis);
                if ((offset - along * axis).norm() > tolerance + 1e-3 * hole.radius) continue;
                // The shaft must reach into the hole.
                if (std::abs(along) > 0.5 * (shaft.length + hole.length)) continue;
                if (best < 0 || gap < best_gap) {
                    best = static_cast<int>(s);
                    best_gap = gap;
                }
            }
        }
        if (best >= 0) out.push_back({static_cast<int>(k), best, 2 * hole.radius});
    }
    return out;
}

std::optional<std::string> metric_size(double diameter) {
    static const double sizes[] = {1.6, 2, 2.5, 3, 4, 5, 6, 8, 10, 12, 14, 16, 20, 24, 27, 30, 36};
    for (double s : sizes) {
        if (std::abs(diameter - s) <= 0.05 * s) return fmt::format("M{}", s);
    }
    return std::nullopt;
}

double round_to(double x, double step) { return std::round(x / step) * step; }

nlohmann::json overlaps_provenance(const std::vector<Overlap>& overlaps, const CadAssembly& assembly) {
    nlohmann::json out = nlohmann::json::array();
    for (const Overlap& o : overlaps) {
        nlohmann::json entry = {
            {"parts",
             {assembly.parts[static_cast<std::size_t>(o.first)].name, assembly.parts[static_cast<std::size_t>(o.second)].name}},
            {"class", to_string(o.kind)},
            {"volume_mm3", round_to(o.volume, 0.001)},
            {"depth_mm", round_to(o.depth, 0.001)},
            {"decided", describe_decision(o)}};
        if (o.kind == OverlapKind::Thread || o.kind == OverlapKind::PressFit) {
            entry["axis"] = {round_to(o.axis[0], 1e-6), round_to(o.axis[1], 1e-6), round_to(o.axis[2], 1e-6)};
            entry["shaft_diameter_mm"] = round_to(2 * o.shaft_radius, 0.001);
            entry["hole_diameter_mm"] = round_to(2 * o.hole_radius, 0.001);
        }
        out.push_back(entry);
    }
    return out;
}

// The unit the values were read in, as the provenance says it.
std::string unit_provenance(const CadAssembly& assembly) {
    std::vector<std::string> declared;
    for (double u : assembly.file_length_units_mm) declared.push_back(describe_length_unit(u));
    const std::string file =
        declared.empty() ? "no length unit (read as millimetres)" : fmt::format("{}", fmt::join(declared, ", "));
    if (assembly.length_unit_overridden)
        return fmt::format("values read as {} (the unit option), where the file declares {}",
                           describe_length_unit(assembly.length_unit_mm), file);
    return fmt::format("the file's unit: {}", file);
}

// Sizes no assembly cell handles are most often a unit the file declares wrongly (Creo's AS1
// declares inches around millimetre values: 4.57 m long, a 68 t plate). Said, not refused: a
// large product is possible.
std::vector<std::string> implausible_sizes(const CadAssembly& assembly, const Product& product) {
    constexpr double widest_plausible_mm = 2000, heaviest_plausible_kg = 1000;
    Box3 whole;
    for (const CadPart& p : assembly.parts)
        for (const Vec3& v : p.mesh.vertices) whole.add(v);
    const double widest = std::max({whole.extent(0), whole.extent(1), whole.extent(2)});
    std::size_t heaviest = 0;
    for (std::size_t k = 1; k < product.parts.size(); ++k)
        if (product.parts[k].attributes.mass.value_or(0) > product.parts[heaviest].attributes.mass.value_or(0)) heaviest = k;
    const double mass = product.parts.empty() ? 0 : product.parts[heaviest].attributes.mass.value_or(0);
    std::vector<std::string> out;
    if (widest > widest_plausible_mm || mass > heaviest_plausible_kg)
        out.push_back(fmt::format(
            "the assembly is {:.2f} m across and its heaviest part, '{}', weighs {:.0f} kg, read in {}; if that is not its size, "
            "give the unit its values are in (the unit option: mm, cm, m, in, ft, um)",
            widest / 1000, product.parts.empty() ? "" : product.parts[heaviest].name, mass,
            describe_length_unit(assembly.length_unit_mm)));
    return out;
}

}  // namespace

CadImport import_cad(const std::string& path, const CadImportOptions& options) {
    if (!(options.tolerance > 0) || options.tolerance > 100) throw RequestError("tolerance", "must be in (0, 100] mm");
    if (!(options.overlap_tolerance >= 0) || options.overlap_tolerance > 100)
        throw RequestError("overlap_tolerance", "must be in [0, 100] mm");
    // Osmium, the densest element, is 2.26e-5 kg/mm^3: beyond 1e-4 (100 g/cm^3) is a slip of the unit.
    if (!(options.default_density > 0) || !(options.default_density <= 1e-4))
        throw RequestError("density",
                           fmt::format("must be in (0, 1e-4] kg/mm^3 (steel is 7.85e-6), not {:g}", options.default_density));
    if (options.directions.empty()) throw RequestError("directions", "needs at least one direction");
    CadImport out;
    // A stop request (Python's Ctrl-C) ends the read at once and the later steps between them.
    const auto stop_requested = [&] {
        if (options.mesh.limits.stop && options.mesh.limits.stop->load()) throw IoError(fmt::format("{}: interrupted", path));
    };
    auto t0 = std::chrono::steady_clock::now();
    StepReadOptions mesh = options.mesh;
    // The meshes' chord error must stay well below the tolerance (step_reader.hpp).
    mesh.linear_deflection = std::min(mesh.linear_deflection, options.tolerance / 4);
    out.assembly = read_step_file(path, mesh);
    CadAssembly& assembly = out.assembly;
    const int n = static_cast<int>(assembly.parts.size());
    if (n > max_supported_parts)
        throw ValidationError(fmt::format("{}: {} parts; asmplan takes at most {}", path, n, max_supported_parts));
    std::vector<ShapeGuess> guesses;
    for (CadPart& p : assembly.parts) {
        analyse_faces(p, 3 * mesh.linear_deflection);
        guesses.push_back(guess_shape(p));
    }
    out.read_seconds = seconds_since(t0);
    stop_requested();

    std::vector<TriangleMesh> meshes;
    for (const CadPart& p : assembly.parts) meshes.push_back(p.mesh);
    t0 = std::chrono::steady_clock::now();
    SweepOptions sweep;
    sweep.tolerance = options.tolerance;
    sweep.threads = options.threads;
    sweep.directions = options.directions;
    sweep.stop = options.mesh.limits.stop;
    out.removal = removal_interference(meshes, sweep);
    out.sweep_seconds = seconds_since(t0);
    stop_requested();
    t0 = std::chrono::steady_clock::now();
    OverlapOptions overlap;
    overlap.tolerance = options.tolerance;
    overlap.contact_depth = options.overlap_tolerance;
    overlap.threads = options.threads;
    overlap.stop = options.mesh.limits.stop;
    out.overlaps = find_overlaps(assembly, meshes, out.removal, guesses, overlap);
    stop_requested();
    resolve_overlaps(out.overlaps, meshes, overlap, out.removal);
    out.overlap_seconds = seconds_since(t0);
    stop_requested();
    t0 = std::chrono::steady_clock::now();
    IntMatrix contact = contact_matrix(meshes, options.tolerance, options.threads, options.mesh.limits.stop);
    out.contact_seconds = seconds_since(t0);
    stop_requested();
    out.threaded = find_threaded_joints(assembly, guesses, options.tolerance);
    // A nut bored at the thread's minor diameter overlaps its shaft: a thread overlap.
    for (const Overlap& o : out.overlaps) {
        if (o.kind != OverlapKind::Thread || guesses[static_cast<std::size_t>(o.second)].fastener != "nut") continue;
        if (std::none_of(out.threaded.begin(), out.threaded.end(), [&](const ThreadedJoint& j) { return j.nut == o.second; }))
            out.threaded.push_back({o.second, o.first, 2 * o.shaft_radius});
    }

    // The base: the named part, else the largest. Chosen before the precedences, which start
    // from it.
    int base = 0;
    if (!options.base_part.empty()) {
        base = -1;
        for (int k = 0; k < n; ++k) {
            const CadPart& p = assembly.parts[static_cast<std::size_t>(k)];
            if (p.name == options.base_part || p.instance_path == options.base_part) base = k;
        }
        if (base < 0) {
            std::vector<std::string> names;
            for (const CadPart& p : assembly.parts) names.push_back(p.name);
            throw RequestError("base", fmt::format("'{}' is not a part of {} (its parts: {})", options.base_part, path, fmt::join(names, ", ")));
        }
    } else {
        for (int k = 1; k < n; ++k)
            if (assembly.parts[static_cast<std::size_t>(k)].volume > assembly.parts[static_cast<std::size_t>(base)].volume) base = k;
    }

    Product& product = out.product;
    product.name = std::filesystem::path(path).stem().string();
    product.source = path;
    product.description = fmt::format("imported from the STEP assembly {} ({} parts)", assembly.root_name, n);
    const auto zero = [&] { return IntMatrix(static_cast<std::size_t>(n), std::vector<int>(static_cast<std::size_t>(n), 0)); };
    product.precedence = zero();
    product.contact = contact;
    for (const ThreadedJoint& j : out.threaded) product.precedence[static_cast<std::size_t>(j.nut)][static_cast<std::size_t>(j.shaft)] = 1;
    // The base is the foundation the others are put on: it goes first.
    for (int k = 0; k < n; ++k)
        if (k != base) product.precedence[static_cast<std::size_t>(k)][static_cast<std::size_t>(base)] = 1;
    out.fastening_precedences = out.threaded.size();
    // A screw in a tapped hole goes in after the part it is screwed into (unless that would
    // reverse an order already set); a nut's thread is one of the joints above.
    for (const Overlap& o : out.overlaps) {
        if (o.kind != OverlapKind::Thread || guesses[static_cast<std::size_t>(o.second)].fastener == "nut") continue;
        const auto screw = static_cast<std::size_t>(o.first), holder = static_cast<std::size_t>(o.second);
        if (product.precedence[holder][screw] == 0 && static_cast<int>(screw) != base && product.precedence[screw][holder] == 0) {
            product.precedence[screw][holder] = 1;
            ++out.fastening_precedences;
        }
    }
    // Stability from contacts, gravity and fastening (cad/support_stability.hpp).
    std::vector<std::pair<int, int>> fastened;
    for (const ThreadedJoint& j : out.threaded) fastened.emplace_back(j.shaft, j.nut);
    for (const Overlap& o : out.overlaps)
        if (o.kind == OverlapKind::Thread && guesses[static_cast<std::size_t>(o.second)].fastener != "nut")
            fastened.emplace_back(o.second, o.first);
    product.stability = support_stability(out.removal, contact, fastened);
    // asmplan's I_d is the assembly direction: part i moving in along d sweeps what its removal
    // along -d sweeps.
    for (Direction d : options.directions) {
        if (out.removal.count(opposite(d))) product.interference[d] = out.removal.at(opposite(d));
    }
    // A direction left out is not free: the parts are simply not assembled along it.
    std::set<Direction> allowed(options.directions.begin(), options.directions.end());

    std::set<int> shafts_with_nut;
    for (const ThreadedJoint& j : out.threaded) shafts_with_nut.insert(j.shaft);
    nlohmann::json parts_provenance = nlohmann::json::array();
    // Mounting positions: each part's grasp point (the centre of its bounding box) from the
    // base's, in the file's axes, which are the product's directions.
    auto centre = [&](int k) {
        const Box3 b = assembly.parts[static_cast<std::size_t>(k)].mesh.bounds();
        return std::array<double, 3>{(b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2, (b.min[2] + b.max[2]) / 2};
    };
    const std::array<double, 3> origin = centre(base);
    for (int k = 0; k < n; ++k) {
        const CadPart& c = assembly.parts[static_cast<std::size_t>(k)];
        const ShapeGuess& g = guesses[static_cast<std::size_t>(k)];
        Part part;
        part.id = k + 1;
        part.name = c.name;
        part.base = k == base;
        const bool fastener = g.fastener.has_value() && *g.fastener != "pin";
        part.type = fastener ? PartType::Fastener : PartType::Functional;
        if (g.fastener == "nut" || ((g.fastener == "bolt" || g.fastener == "screw") && !shafts_with_nut.count(k))) part.operation = "screw";
        else if (g.fastener == "rivet") part.operation = "rivet";
        // Candidate directions: those along which the part can go in past its base and the
        // parts that must precede it; the interference decides the rest per state.
        for (Direction d : options.directions) {
            if (!product.interference.count(d)) continue;
            const IntMatrix& m = product.interference.at(d);
            bool free = true;
            for (int j = 0; j < n && free; ++j) {
                const bool before = j == base || product.precedence[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] == 1;
                if (j != k && before && m[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)]) free = false;
            }
            if (free) part.directions.push_back(d);
        }
        if (part.directions.empty() && allowed.size() < all_directions.size()) part.directions.assign(allowed.begin(), allowed.end());
        const double density = c.density.value_or(options.default_density);
        PartAttributes& a = part.attributes;
        a.mass = round_to(c.volume * density, 1e-6);
        a.shape = g.shape;
        a.length = round_to(g.length, 0.01);
        a.breadth = round_to(g.breadth, 0.01);
        a.height = round_to(g.height, 0.01);
        if (g.diameter) a.diameter = g.diameter;
        if (!g.diameter && (g.shape == "cylindrical" || g.shape == "disc_shaped")) {
            double widest = 0;
            for (const CylinderFace& cyl : c.cylinders) if (!cyl.hole) widest = std::max(widest, 2 * cyl.radius);
            if (widest > 0) a.diameter = round_to(widest, 0.01);
        }
        if (fastener) {
            a.fastener_type = g.fastener;
            if (g.head_type) a.head_type = g.head_type;
            if (g.head_size) a.head_size_1 = g.head_size;
            if (g.head_size_2) a.head_size_2 = g.head_size_2;
            if (g.diameter) a.specification = metric_size(*g.diameter);
        }
        const std::array<double, 3> at = centre(k);
        part.mounting = {{round_to(at[0] - origin[0], 0.001), round_to(at[1] - origin[1], 0.001), round_to(at[2] - origin[2], 0.001)}};
        product.parts.push_back(part);
        nlohmann::json derived = {
            {"id", k + 1}, {"instance", c.instance_path}, {"definition", c.product_name},
            {"volume_mm3", round_to(c.volume, 0.001)},
            {"density_kg_mm3", density},
            {"density_from", c.density ? "the file's material" : "the default"},
            {"shape_from", "faces and proportions"},
            {"placement", c.placement},
        };
        if (g.fastener) derived["fastener_from"] = g.fastener_reason;
        parts_provenance.push_back(derived);
    }
    // Subassemblies from the product tree.
    std::vector<std::vector<int>> members(assembly.nodes.size());
    for (int k = 0; k < n; ++k)
        for (int node : assembly.parts[static_cast<std::size_t>(k)].ancestors) members[static_cast<std::size_t>(node)].push_back(k + 1);
    if (options.subassemblies == SubassemblyLevel::Top) {
        for (std::size_t node = 1; node < assembly.nodes.size(); ++node) {
            if (assembly.nodes[node].depth == 1 && members[node].size() >= 2)
                product.subassemblies.push_back({assembly.nodes[node].name, members[node], SubassemblyKind::Unspecified});
        }
    } else if (options.subassemblies == SubassemblyLevel::Lowest) {
        std::map<int, std::vector<int>> groups;
        for (int k = 0; k < n; ++k) {
            const auto& chain = assembly.parts[static_cast<std::size_t>(k)].ancestors;
            for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
                if (*it != 0 && members[static_cast<std::size_t>(*it)].size() >= 2) {
                    groups[*it].push_back(k + 1);
                    break;
                }
            }
        }
        for (const auto& [node, ids] : groups)
            if (ids.size() >= 2) product.subassemblies.push_back({assembly.nodes[static_cast<std::size_t>(node)].path.substr(assembly.nodes.front().path.size() + 1), ids, SubassemblyKind::Unspecified});
    }
    // Subassembly names must be unique; the top level's instance names are.
    nlohmann::json tree = nlohmann::json::array();
    for (std::size_t node = 0; node < assembly.nodes.size(); ++node)
        tree.push_back({{"path", assembly.nodes[node].path}, {"parts", members[node]}});
    nlohmann::json threaded = nlohmann::json::array();
    for (const ThreadedJoint& j : out.threaded)
        threaded.push_back({{"nut", j.nut + 1}, {"shaft", j.shaft + 1}, {"diameter_mm", round_to(j.diameter, 0.01)}});
    std::vector<std::string> direction_names;
    for (Direction d : options.directions) direction_names.emplace_back(to_string(d));
    product.provenance = {
        {"source", fmt::format("STEP assembly {} (root product '{}'), read with OpenCASCADE XCAF; units mm",
                               std::filesystem::path(path).filename().string(), assembly.root_name)},
        {"length_unit", unit_provenance(assembly)},
        {"up", fmt::format("the file's {} axis, turned onto +z", to_string(options.mesh.up))},
        {"derived_by", "asmplan import-cad"},
        {"tolerance_mm", options.tolerance},
        {"mesh_deflection_mm", mesh.linear_deflection},
        {"directions", direction_names},
        {"derived",
         {"interference: assembly by disassembly; I_d[i][j] = 1 when part i, moved out of the assembled product along the "
          "opposite of d, sweeps through part j (both meshes shrunk by half the tolerance, so touching faces do not collide)",
          "contact: part meshes at most the tolerance apart (FCL distance)",
          "precedence: the base first, and a nut after the bolt or rod it is threaded on (coaxial cylinders of one "
          "diameter); geometry alone lets a nut slide along an unthreaded shaft",
          fmt::format("overlaps in the assembled state: a thread or press fit (a shaft coaxial with a narrower hole) is swept "
                      "with the shaft narrowed to the hole; an overlap at most {:g} mm thick is contact; any other is a "
                      "defect, swept with both parts shrunk by its depth, or blocking neither way when one holds the other",
                      options.overlap_tolerance),
          "precedence from a thread: a nut after its shaft, a screw after the part it is screwed into",
          "directions: those along which a part goes in past the base and its predecessors",
          "attributes: mass from volume and density, shape class, sizes and fastener data guessed from the faces and names",
          fmt::format("base: {}", options.base_part.empty() ? "the part of largest volume" : "named by the import's base option"),
          fmt::format("subassemblies: the product tree, level '{}'", to_string(options.subassemblies)),
          "mounting: each part's bounding-box centre from the base's, in the file's axes"}},
        {"gaps",
         {"stability: scored for consecutive pairs (the product model's), not as a static check of each partial assembly",
          "mounting: positions only; the part's orientation is not carried to the robot targets"}},
        {"product_tree", tree},
        {"threaded_joints", threaded},
        {"overlaps", overlaps_provenance(out.overlaps, assembly)},
        {"parts", parts_provenance},
    };
    out.warnings = assembly.warnings;
    for (std::string& w : implausible_sizes(assembly, product)) out.warnings.push_back(std::move(w));
    if (!out.warnings.empty()) product.provenance["warnings"] = out.warnings;
    return out;
}

}  // namespace asmplan
