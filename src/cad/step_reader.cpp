// SPDX-License-Identifier: Apache-2.0
// The STEP reader: XCAF (STEPCAFControl_Reader) keeps the product tree, instance names and
// placements that the plain STEPControl_Reader flattens away. Each part definition is meshed
// once (BRepMesh) and its triangles are placed per instance, so eight instances of one nut cost
// one meshing.
//
// What OpenCASCADE sees is first held to the bounds of cad/step_part21 (nesting, entities, units,
// sizes), and it reads in a child process (util/child_process): a fault inside it ends that
// process, and the file is reported unreadable, where converting the fault to an exception (as
// OpenCASCADE's own signal handlers do) would carry on in whatever state the fault left.
#include "cad/step_reader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include <sstream>

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TCollection_AsciiString.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_MaterialTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include "cad/part_solids.hpp"
#include "cad/quiet_messenger.hpp"
#include "cad/step_part21.hpp"
#include "util/child_process.hpp"
#include "util/errors.hpp"
#include "util/file.hpp"

namespace asmplan {

namespace {

std::string label_name(const TDF_Label& label) {
    Handle(TDataStd_Name) name;
    if (!label.FindAttribute(TDataStd_Name::GetID(), name)) return {};
    TCollection_AsciiString text(name->Get());
    return text.ToCString();
}

// Names go into product files, robot program comments and HTML: keep printable ASCII only.
std::string clean_name(const std::string& s) {
    std::string out;
    for (char c : s) out += (static_cast<unsigned char>(c) >= 32 && static_cast<unsigned char>(c) < 127) ? c : '_';
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

Placement to_placement(const gp_Trsf& t) {
    Placement p{};
    for (int r = 1; r <= 3; ++r) {
        for (int c = 1; c <= 4; ++c) p[static_cast<std::size_t>((r - 1) * 4 + (c - 1))] = t.Value(r, c);
    }
    return p;
}

// One meshed part definition, in its own frame.
struct Prototype {
    TriangleMesh mesh;
    double volume = 0, area = 0;
    Vec3 local_size{0, 0, 0};
};

// The turn that takes the file's up axis onto +z (right-handed, the least turn).
gp_Trsf turn_up(Direction up) {
    gp_Trsf t;
    const double quarter = M_PI / 2;
    switch (up) {
        case Direction::PlusZ: break;
        case Direction::MinusZ: t.SetRotation(gp::OX(), M_PI); break;
        case Direction::PlusY: t.SetRotation(gp::OX(), quarter); break;
        case Direction::MinusY: t.SetRotation(gp::OX(), -quarter); break;
        case Direction::PlusX: t.SetRotation(gp::OY(), -quarter); break;
        case Direction::MinusX: t.SetRotation(gp::OY(), quarter); break;
    }
    return t;
}

struct Reader {
    const std::string& path;
    const StepReadOptions& options;
    // Values read in another unit than the file declares: shapes are scaled by this, and an
    // instance's placement keeps its turn with its shift scaled (the scale conjugated through it).
    double rescale;
    Handle(XCAFDoc_ShapeTool) shapes;
    CadAssembly out;
    std::map<int, std::optional<Prototype>> prototypes;  // by the label's tag; none: no volume
    std::map<int, int> open_faces_of;                    // by the label's tag, for those of no volume
    // Leaves of faces that close no volume: the node they are in, their path, their faces.
    struct SurfaceLeaf {
        int parent;
        std::string path;
        int faces;
    };
    std::vector<SurfaceLeaf> surface_leaves;
    std::map<int, std::pair<std::optional<double>, std::string>> materials;

    // The part's solids meshed, or none when the leaf has no volume: reference geometry (no face
    // outside a solid of no volume: a datum, a sketch, a wireframe), skipped as not a part, or
    // faces that close no volume, which walk() and surface_leaves_checked() decide about.
    const std::optional<Prototype>& prototype(const TDF_Label& definition, const std::string& part_name) {
        const int key = definition.Tag();
        if (auto it = prototypes.find(key); it != prototypes.end()) return it->second;
        TopoDS_Shape whole = XCAFDoc_ShapeTool::GetShape(definition);
        if (rescale != 1) {
            gp_Trsf scale;
            scale.SetScale(gp::Origin(), rescale);
            whole = BRepBuilderAPI_Transform(whole, scale, true).Shape();
        }
        // Sewn within 0.01 mm: far below any feature a fixture or gripper meets, far above the
        // gaps a CAD system leaves between the faces of one body.
        const PartSolids kept = part_solids(whole, 0.01);
        out.skipped += kept.skipped;
        if (kept.count == 0) {
            if (kept.skipped.open_faces == 0) ++out.skipped.reference_leaves;
            open_faces_of[key] = kept.skipped.open_faces;
            return prototypes.emplace(key, std::nullopt).first->second;
        }
        // The solids keep the whole shape's own location (the explorer composes it), so the mesh
        // is in the located frame walk() expects.
        const TopoDS_Shape shape = kept.solids;
        if (!BRepCheck_Analyzer(shape).IsValid())
            throw ValidationError(fmt::format("{}: part '{}' has a broken shape (BRepCheck finds invalid topology or geometry)",
                                              path, part_name));
        Prototype p;
        GProp_GProps volume_props, surface_props;
        BRepGProp::VolumeProperties(shape, volume_props);
        BRepGProp::SurfaceProperties(shape, surface_props);
        p.volume = std::abs(volume_props.Mass());
        p.area = surface_props.Mass();
        Bnd_Box box;
        BRepBndLib::AddOptimal(shape, box, false, false);
        double x0, y0, z0, x1, y1, z1;
        box.Get(x0, y0, z0, x1, y1, z1);
        p.local_size = {x1 - x0, y1 - y0, z1 - z0};
        // Before meshing at a fraction of a millimetre: a part a kilometre wide would take hours.
        const double widest = std::max({p.local_size[0], p.local_size[1], p.local_size[2]});
        if (box.IsVoid() || !std::isfinite(widest) || widest > options.max_part_size)
            throw ValidationError(fmt::format(
                "{}: part '{}' is {} wide; asmplan takes parts up to {:g} mm (is the file's unit right?)", path, part_name,
                std::isfinite(widest) && !box.IsVoid() ? fmt::format("{:g} mm", widest) : "unmeasurably", options.max_part_size));
        BRepMesh_IncrementalMesh mesher(shape, options.linear_deflection, false, options.angular_deflection, false);
        if (!mesher.IsDone())
            throw ValidationError(fmt::format("{}: part '{}' could not be meshed", path, part_name));
        int face_index = 0;
        for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next(), ++face_index) {
            const TopoDS_Face& face = TopoDS::Face(e.Current());
            TopLoc_Location location;
            Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
            if (triangulation.IsNull())
                throw ValidationError(fmt::format("{}: part '{}': face {} could not be meshed", path, part_name, face_index + 1));
            const gp_Trsf& t = location.Transformation();
            const int base = static_cast<int>(p.mesh.vertices.size());
            for (int k = 1; k <= triangulation->NbNodes(); ++k) {
                gp_Pnt q = triangulation->Node(k).Transformed(t);
                p.mesh.vertices.push_back({q.X(), q.Y(), q.Z()});
            }
            const bool reversed = face.Orientation() == TopAbs_REVERSED;
            for (int k = 1; k <= triangulation->NbTriangles(); ++k) {
                int a, b, c;
                triangulation->Triangle(k).Get(a, b, c);
                if (reversed) std::swap(b, c);
                p.mesh.triangles.push_back({base + a - 1, base + b - 1, base + c - 1});
                p.mesh.triangle_face.push_back(face_index);
            }
        }
        if (p.mesh.triangles.empty()) throw ValidationError(fmt::format("{}: part '{}' has no faces to mesh", path, part_name));
        return prototypes.emplace(key, std::move(p)).first->second;
    }

    // A body of surfaces beside a solid body in the same component is that component's
    // construction geometry (Fusion 360 writes a screw's cosmetic thread so): skipped. One with
    // no solid beside it, or directly under the root, is a part that cannot be planned: refused.
    void surface_leaves_checked() {
        for (const SurfaceLeaf& leaf : surface_leaves) {
            const bool beside_a_solid = leaf.parent > 0 && std::any_of(out.parts.begin(), out.parts.end(), [&](const CadPart& p) {
                                            return !p.ancestors.empty() && p.ancestors.back() == leaf.parent;
                                        });
            if (!beside_a_solid)
                throw ValidationError(fmt::format(
                    "{}: part '{}' has no volume: {} face{} that close{} no solid (a surface model that cannot be sewn, or "
                    "a corrupt file)",
                    path, leaf.path, leaf.faces, leaf.faces == 1 ? "" : "s", leaf.faces == 1 ? "s" : ""));
            ++out.skipped.surface_leaves;
        }
    }

    std::pair<std::optional<double>, std::string> material(const TDF_Label& definition) {
        const int key = definition.Tag();
        if (auto it = materials.find(key); it != materials.end()) return it->second;
        std::pair<std::optional<double>, std::string> m;
        // OpenCASCADE keeps a STEP material density in g/cm^3.
        const double density = XCAFDoc_MaterialTool::GetDensityForShape(definition);
        if (!std::isfinite(density) || density < 0 || density > 100)
            throw ValidationError(fmt::format("{}: part '{}' has a material density of {:g} g/cm^3; a density is in (0, 100]",
                                              path, clean_name(label_name(definition)), density));
        if (density > 0) m.first = density * 1e-6;
        return materials.emplace(key, m).first->second;
    }

    gp_Trsf rescaled(gp_Trsf t) const {
        if (rescale != 1) t.SetTranslationPart(t.TranslationPart() * rescale);
        return t;
    }

    void walk(const TDF_Label& label, const gp_Trsf& above, int parent_node) {
        TDF_Label definition = label;
        gp_Trsf here = above;
        std::string name = clean_name(label_name(label));
        if (XCAFDoc_ShapeTool::IsReference(label)) {
            XCAFDoc_ShapeTool::GetReferredShape(label, definition);
            here = above * rescaled(XCAFDoc_ShapeTool::GetLocation(label).Transformation());
        }
        const std::string product = clean_name(label_name(definition));
        if (name.empty()) name = product.empty() ? "unnamed" : product;
        const std::string parent_path = parent_node < 0 ? std::string() : out.nodes[static_cast<std::size_t>(parent_node)].path + "/";
        if (XCAFDoc_ShapeTool::IsAssembly(definition)) {
            AssemblyNode node;
            node.name = name;
            node.path = parent_path + name;
            node.parent = parent_node;
            node.depth = parent_node < 0 ? 0 : out.nodes[static_cast<std::size_t>(parent_node)].depth + 1;
            out.nodes.push_back(node);
            const int index = static_cast<int>(out.nodes.size()) - 1;
            TDF_LabelSequence components;
            XCAFDoc_ShapeTool::GetComponents(definition, components);
            for (int k = 1; k <= components.Length(); ++k) walk(components.Value(k), here, index);
            return;
        }
        CadPart part;
        part.name = name;
        part.product_name = product.empty() ? name : product;
        part.instance_path = parent_path + name;
        for (int n = parent_node; n >= 0; n = out.nodes[static_cast<std::size_t>(n)].parent) part.ancestors.insert(part.ancestors.begin(), n);
        // A leaf shape may carry its own location besides the instance's.
        const TopoDS_Shape own = XCAFDoc_ShapeTool::GetShape(definition);
        const gp_Trsf placement = here * rescaled(own.Location().Transformation());
        part.placement = to_placement(placement);
        const std::optional<Prototype>& kept = prototype(definition, part.instance_path);
        if (!kept) {
            if (const int faces = open_faces_of[definition.Tag()]; faces > 0)
                surface_leaves.push_back({parent_node, part.instance_path, faces});
            return;  // not a part
        }
        const Prototype& p = *kept;
        // The prototype's mesh is in the shape's located frame; GetShape included its own location.
        const gp_Trsf& t = here;
        part.mesh.triangles = p.mesh.triangles;
        part.mesh.triangle_face = p.mesh.triangle_face;
        part.mesh.vertices.reserve(p.mesh.vertices.size());
        for (const Vec3& v : p.mesh.vertices) {
            gp_Pnt q = gp_Pnt(v[0], v[1], v[2]).Transformed(t);
            part.mesh.vertices.push_back({q.X(), q.Y(), q.Z()});
        }
        // A mirroring placement turns the winding inside out.
        if (t.IsNegative()) {
            for (auto& tri : part.mesh.triangles) std::swap(tri[1], tri[2]);
        }
        part.volume = p.volume;
        part.area = p.area;
        part.local_size = p.local_size;
        std::tie(part.density, part.material) = material(definition);
        out.parts.push_back(std::move(part));
    }
};

// In the child process: OpenCASCADE reads the text already read and scanned (not the file
// again, which may have changed since).
CadAssembly read_in_this_process(const std::string& text, const std::string& path, const StepReadOptions& options,
                                 double rescale) {
    QuietMessenger quiet;
    try {
        Interface_Static::SetCVal("xstep.cascade.unit", "MM");
        Handle(TDocStd_Document) document;
        XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", document);
        // The application keeps every document it made until it is closed.
        struct Closer {
            Handle(TDocStd_Document)& doc;
            ~Closer() {
                if (!doc.IsNull() && doc->IsOpened()) XCAFApp_Application::GetApplication()->Close(doc);
            }
        } closer{document};
        STEPCAFControl_Reader reader;
        reader.SetNameMode(true);
        reader.SetMatMode(true);
        reader.SetColorMode(false);
        reader.SetLayerMode(false);
        std::istringstream stream(text);
        if (reader.ChangeReader().ReadStream(path.c_str(), stream) != IFSelect_RetDone)
            throw ParseError(fmt::format("{}: the STEP reader refused the file (syntax or schema error)", path));
        if (!reader.Transfer(document)) throw ParseError(fmt::format("{}: no shape could be transferred from the file", path));
        Reader r{path, options, rescale, XCAFDoc_DocumentTool::ShapeTool(document->Main()), {}, {}, {}, {}, {}};
        r.out.source = path;
        r.out.linear_deflection = options.linear_deflection;
        TDF_LabelSequence roots;
        r.shapes->GetFreeShapes(roots);
        if (roots.IsEmpty()) throw ValidationError(fmt::format("{}: the file holds no shape", path));
        if (roots.Length() == 1 && XCAFDoc_ShapeTool::IsAssembly(roots.Value(1))) {
            r.walk(roots.Value(1), turn_up(options.up), -1);
        } else {
            // Several free shapes, or one part: a root of their own, named after the file.
            AssemblyNode root;
            root.name = root.path = std::filesystem::path(path).stem().string();
            r.out.nodes.push_back(root);
            for (int k = 1; k <= roots.Length(); ++k) r.walk(roots.Value(k), turn_up(options.up), 0);
        }
        r.out.root_name = r.out.nodes.front().name;
        r.surface_leaves_checked();
        if (r.out.parts.empty()) throw ValidationError(fmt::format("{}: the assembly has no part with a solid", path));
        // A name that repeats (nut_3 in each of six nut-bolt assemblies) is lengthened by its
        // parents' instance names until it is unique.
        for (int level = 1;; ++level) {
            std::map<std::string, int> seen;
            for (const CadPart& p : r.out.parts) ++seen[p.name];
            bool repeated = false;
            for (CadPart& p : r.out.parts) {
                if (seen[p.name] < 2) continue;
                repeated = true;
                const int depth = static_cast<int>(p.ancestors.size()) - level;
                std::string name = p.instance_path;
                if (depth > 0) {
                    std::size_t cut = 0;
                    for (int k = 0; k < depth; ++k) cut = name.find('/', cut) + 1;
                    name = name.substr(cut);
                }
                p.name = name;
            }
            if (!repeated || level > 64) break;
        }
        return std::move(r.out);
    } catch (const Standard_Failure& failure) {
        throw ParseError(fmt::format("{}: the file is corrupt or not readable: OpenCASCADE failed with {} ({})", path,
                                     failure.DynamicType()->Name(), failure.GetMessageString()));
    }
}

}  // namespace

CadAssembly read_step_file(const std::string& path, const StepReadOptions& options) {
    // Through the guarded reader: a regular file of bounded size, recorded as an input so that
    // no output of the command can replace it (util/file.hpp).
    const std::string text = read_text_file(path);
    if (text.substr(0, 256).find("ISO-10303-21") == std::string::npos)
        throw ParseError(fmt::format("{}: not a STEP file (a STEP file starts with 'ISO-10303-21;')", path));
    if (!(options.linear_deflection > 0) || !(options.angular_deflection > 0))
        throw UsageError("the mesh deflections must be positive");
    if (!(options.max_part_size > 0) || !(options.limits.seconds > 0) || options.limits.memory_bytes == 0)
        throw UsageError("the STEP reader's part size, time and memory limits must be positive");
    const StepScan scan = scan_step_part21(text, path);
    std::vector<double> units = scan.length_units_mm;
    std::sort(units.begin(), units.end());
    units.erase(std::unique(units.begin(), units.end(), [](double a, double b) { return std::abs(a - b) <= 1e-9 * b; }),
                units.end());
    // OpenCASCADE converts each declared unit to millimetres; a file that declares none is read
    // as millimetres.
    const double file_unit = units.empty() ? 1.0 : units.front();
    double rescale = 1;
    if (options.length_unit_mm) {
        if (!(*options.length_unit_mm > 0) || !std::isfinite(*options.length_unit_mm))
            throw UsageError("the length unit to read a STEP file in must be a positive number of millimetres");
        if (units.size() > 1)
            throw UsageError(
                fmt::format("{}: the file gives its geometry in {} length units ({}); a unit given in place of "
                            "the file's applies to a file of one",
                            path, units.size(), fmt::join(units, " mm, ")));
        rescale = *options.length_unit_mm / file_unit;
    }
    const ChildOutcome outcome = run_in_child(
        [&] { return cad_assembly_to_bytes(read_in_this_process(text, path, options, rescale)); }, options.limits, path);
    if (!outcome.answered)
        throw ParseError(fmt::format("{}: the file is corrupt or not readable: OpenCASCADE's reader {}", path, outcome.failure));
    CadAssembly assembly = cad_assembly_from_bytes(outcome.answer);
    assembly.file_length_units_mm = units;
    assembly.length_unit_mm = options.length_unit_mm.value_or(file_unit);
    assembly.length_unit_overridden = options.length_unit_mm.has_value();
    return assembly;
}

}  // namespace asmplan
