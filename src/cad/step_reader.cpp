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
#include <string_view>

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
#include <Resource_FormatType.hxx>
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

// A label's name as UTF-8. XCAF keeps names as UTF-16, decoded from the file's strings (ISO
// 10303-21's \X2\ escapes, or raw bytes in the code page the reader was given).
std::string label_name(const TDF_Label& label) {
    Handle(TDataStd_Name) name;
    if (!label.FindAttribute(TDataStd_Name::GetID(), name)) return {};
    const TCollection_ExtendedString& text = name->Get();
    std::string out(static_cast<std::size_t>(text.LengthOfCString()) + 1, '\0');
    char* buffer = out.data();
    out.resize(static_cast<std::size_t>(std::max(0, text.ToUTF8CString(buffer))));
    return out;
}

// Names go into product files, robot programs, HTML and terminals, each of which escapes or
// checks what it writes; here control characters (C0, DEL, C1) become '_' and the ends are
// trimmed, and any other character of the file's text is kept.
std::string clean_name(const std::string& s) {
    std::string out;
    for (std::size_t k = 0; k < s.size(); ++k) {
        const auto c = static_cast<unsigned char>(s[k]);
        if (c == 0xC2 && k + 1 < s.size() && static_cast<unsigned char>(s[k + 1]) >= 0x80 &&
            static_cast<unsigned char>(s[k + 1]) <= 0x9F) {
            out += '_';
            ++k;
            continue;
        }
        out += c < 32 || c == 127 ? '_' : static_cast<char>(c);
    }
    const auto first = out.find_first_not_of(' ');
    if (first == std::string::npos) return {};
    return out.substr(first, out.find_last_not_of(' ') - first + 1);
}

// A name no person gave: empty, OpenCASCADE's label of an unnamed instance ("=>[0:1:1:3]"), a
// shape type it names an unnamed shape by ("SOLID"), SolidWorks' instance ids ("NAUO19", after
// the NEXT_ASSEMBLY_USAGE_OCCURRENCE entity), or text that did not decode (U+FFFD).
bool generated_name(const std::string& s) {
    if (s.empty() || s.rfind("=>[", 0) == 0 || s.find("\xEF\xBF\xBD") != std::string::npos) return true;
    static const std::set<std::string> shape_types{"SOLID", "SHELL", "COMPOUND", "COMPSOLID", "FACE",
                                                   "WIRE",  "EDGE",  "VERTEX",   "SHAPE"};
    if (shape_types.count(s)) return true;
    if (s.size() > 4 && s.rfind("NAUO", 0) == 0 &&
        std::all_of(s.begin() + 4, s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }))
        return true;
    return std::all_of(s.begin(), s.end(), [](char c) { return c == '_' || c == ' ' || c == '?'; });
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
    std::vector<std::string> node_definitions;  // per node of out.nodes, its definition's name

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
            // BRepMesh leaves some faces bare at a fine deflection (a cone of the Fusion 360 arm
            // of ../shared/cad/real): that face alone is meshed again, 10 and then 100 times
            // coarser, with a wider angle, and counted.
            for (double coarser : {10.0, 100.0}) {
                if (!triangulation.IsNull()) break;
                BRepMesh_IncrementalMesh again(face, options.linear_deflection * coarser, false, 0.8, false);
                triangulation = BRep_Tool::Triangulation(face, location);
                if (!triangulation.IsNull()) ++out.skipped.coarse_faces;
            }
            if (triangulation.IsNull())
                throw ValidationError(fmt::format("{}: part '{}': face {} could not be meshed, even 100 times coarser", path,
                                                  part_name, face_index + 1));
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
            node_definitions.push_back(product);
            const int index = static_cast<int>(out.nodes.size()) - 1;
            TDF_LabelSequence components;
            XCAFDoc_ShapeTool::GetComponents(definition, components);
            for (int k = 1; k <= components.Length(); ++k) walk(components.Value(k), here, index);
            return;
        }
        CadPart part;
        part.name = name;
        part.product_name = product;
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

// Names as users know them (issue 29, item 6). A part is called by its definition's name (the
// product it is an instance of: "bolt_M8"), else by its instance's, else by the nearest
// component above it that has a name (Creo writes a part with datums as a component holding an
// unnamed solid), else "part"; a node by its instance's name, else its definition's. A name
// that repeats is numbered in the file's order ("bolt_M8 #3"). Paths are made again from the
// nodes' names; each part keeps its instance's own name at the end of its path.
void name_as_users_know_them(CadAssembly& out, const std::vector<std::string>& node_definitions) {
    // Numbered within each group of one key: siblings for nodes (their paths stay unique), the
    // whole product for parts.
    const auto numbered = [](std::vector<std::string>& names, const std::vector<int>& group) {
        std::map<std::pair<int, std::string>, int> uses, seen;
        for (std::size_t k = 0; k < names.size(); ++k) ++uses[{group[k], names[k]}];
        for (std::size_t k = 0; k < names.size(); ++k)
            if (uses[{group[k], names[k]}] > 1) names[k] = fmt::format("{} #{}", names[k], ++seen[{group[k], names[k]}]);
    };
    std::vector<std::string> node_names;
    std::vector<int> parents;
    for (std::size_t k = 0; k < out.nodes.size(); ++k) {
        const std::string& instance = out.nodes[k].name;
        const std::string& definition = node_definitions[k];
        node_names.push_back(!generated_name(instance) || generated_name(definition) ? instance : definition);
        parents.push_back(out.nodes[k].parent);
    }
    const std::vector<std::string> node_base = node_names;
    numbered(node_names, parents);
    for (std::size_t k = 0; k < out.nodes.size(); ++k) {
        AssemblyNode& node = out.nodes[k];
        node.name = node_names[k];
        node.path = node.parent < 0 ? node.name : out.nodes[static_cast<std::size_t>(node.parent)].path + "/" + node.name;
    }
    std::vector<std::string> part_names;
    for (CadPart& p : out.parts) {
        // Until now the part's name is its instance's, as the walk read it.
        p.instance_path =
            p.ancestors.empty() ? p.name : out.nodes[static_cast<std::size_t>(p.ancestors.back())].path + "/" + p.name;
        std::string base = !generated_name(p.product_name) ? p.product_name : !generated_name(p.name) ? p.name : "";
        for (auto it = p.ancestors.rbegin(); base.empty() && it != p.ancestors.rend(); ++it)
            if (*it != 0 && !generated_name(node_base[static_cast<std::size_t>(*it)]))
                base = node_base[static_cast<std::size_t>(*it)];
        if (base.empty()) base = "part";
        p.product_name = base;
        part_names.push_back(base);
    }
    numbered(part_names, std::vector<int>(part_names.size(), 0));
    // A definition named like another's numbered instance ("nut #2" beside two "nut"): the path
    // tells them apart.
    std::map<std::string, int> uses;
    for (const std::string& name : part_names) ++uses[name];
    for (std::size_t k = 0; k < out.parts.size(); ++k)
        out.parts[k].name =
            uses[part_names[k]] > 1 ? fmt::format("{} ({})", part_names[k], out.parts[k].instance_path) : part_names[k];
}

Resource_FormatType format_type(const std::string& codepage) {
    static const std::map<std::string, Resource_FormatType> types{{"utf8", Resource_FormatType_UTF8},
                                                                  {"cp1250", Resource_FormatType_CP1250},
                                                                  {"cp1251", Resource_FormatType_CP1251},
                                                                  {"cp1252", Resource_FormatType_CP1252},
                                                                  {"cp1253", Resource_FormatType_CP1253},
                                                                  {"cp1254", Resource_FormatType_CP1254},
                                                                  {"cp1255", Resource_FormatType_CP1255},
                                                                  {"cp1256", Resource_FormatType_CP1256},
                                                                  {"cp1257", Resource_FormatType_CP1257},
                                                                  {"cp1258", Resource_FormatType_CP1258},
                                                                  {"iso8859-1", Resource_FormatType_iso8859_1},
                                                                  {"iso8859-2", Resource_FormatType_iso8859_2},
                                                                  {"iso8859-3", Resource_FormatType_iso8859_3},
                                                                  {"iso8859-4", Resource_FormatType_iso8859_4},
                                                                  {"iso8859-5", Resource_FormatType_iso8859_5},
                                                                  {"iso8859-6", Resource_FormatType_iso8859_6},
                                                                  {"iso8859-7", Resource_FormatType_iso8859_7},
                                                                  {"iso8859-8", Resource_FormatType_iso8859_8},
                                                                  {"iso8859-9", Resource_FormatType_iso8859_9},
                                                                  {"cp850", Resource_FormatType_CP850},
                                                                  {"sjis", Resource_FormatType_SJIS},
                                                                  {"euc", Resource_FormatType_EUC},
                                                                  {"gb", Resource_FormatType_GB}};
    const auto it = types.find(codepage);
    if (it == types.end())
        throw UsageError(
            fmt::format("'{}' is not a code page the STEP reader knows ({})", codepage, fmt::join(step_codepages(), ", ")));
    return it->second;
}

// Whether the text is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most
// U+10FFFF).
bool well_formed_utf8(const std::string& text) {
    for (std::size_t k = 0; k < text.size();) {
        const auto c = static_cast<unsigned char>(text[k]);
        if (c < 0x80) {
            ++k;
            continue;
        }
        const int length = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
        if (length == 0 || k + static_cast<std::size_t>(length) > text.size()) return false;
        for (int b = 1; b < length; ++b)
            if ((static_cast<unsigned char>(text[k + static_cast<std::size_t>(b)]) & 0xC0) != 0x80) return false;
        const auto second = static_cast<unsigned char>(text[k + 1]);
        if ((c == 0xE0 && second < 0xA0) || (c == 0xED && second > 0x9F) || (c == 0xF0 && second < 0x90) ||
            (c == 0xF4 && second > 0x8F))
            return false;
        k += static_cast<std::size_t>(length);
    }
    return true;
}

// Whether an entity the names come from (PRODUCT, NEXT_ASSEMBLY_USAGE_OCCURRENCE) holds text
// that is not UTF-8. Other entities' text is not looked at: a Chinese SolidWorks writes its
// PRODUCT_DEFINITION ids in GBK, which no name shows.
bool names_not_utf8(const std::string& text) {
    for (const std::string_view entity : {std::string_view("PRODUCT"), std::string_view("NEXT_ASSEMBLY_USAGE_OCCURRENCE")}) {
        for (std::size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at + 1)) {
            if (at > 0 && (std::isalnum(static_cast<unsigned char>(text[at - 1])) != 0 || text[at - 1] == '_')) continue;
            std::size_t k = at + entity.size();
            while (k < text.size() && (text[k] == ' ' || text[k] == '\n' || text[k] == '\r')) ++k;
            if (k >= text.size() || text[k] != '(') continue;
            const std::size_t end = text.find(';', k);
            if (!well_formed_utf8(text.substr(k, end == std::string::npos ? std::string::npos : end - k))) return true;
        }
    }
    return false;
}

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
        // The names are decoded in this code page (an enumeration in the order of
        // Resource_FormatType), a setting the reader's constructor has just defined.
        if (!Interface_Static::SetIVal("read.step.codepage", static_cast<int>(format_type(options.codepage))))
            throw ParseError(fmt::format("{}: OpenCASCADE's STEP reader takes no code page", path));
        reader.SetNameMode(true);
        reader.SetMatMode(true);
        reader.SetColorMode(false);
        reader.SetLayerMode(false);
        std::istringstream stream(text);
        if (reader.ChangeReader().ReadStream(path.c_str(), stream) != IFSelect_RetDone)
            throw ParseError(fmt::format("{}: the STEP reader refused the file (syntax or schema error)", path));

        if (!reader.Transfer(document)) throw ParseError(fmt::format("{}: no shape could be transferred from the file", path));
        Reader r{path, options, rescale, XCAFDoc_DocumentTool::ShapeTool(document->Main()), {}, {}, {}, {}, {}, {}};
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
        if (r.node_definitions.size() < r.out.nodes.size()) r.node_definitions.resize(r.out.nodes.size());
        name_as_users_know_them(r.out, r.node_definitions);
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
    format_type(options.codepage);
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
    if (options.codepage == "utf8" && names_not_utf8(text))
        assembly.warnings.push_back(
            "the file writes its names in an 8-bit code page, not UTF-8 (ISO 10303-21 wants \\X2\\ escapes), so they read "
            "garbled; give the code page (the codepage option: cp1251 for Cyrillic, cp1252 for Western European, ...)");
    return assembly;
}

}  // namespace asmplan
