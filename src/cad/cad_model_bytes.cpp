// SPDX-License-Identifier: Apache-2.0
// A CadAssembly in the byte order and width of the machine that wrote it: both ends are the
// same program on the same machine (the STEP reader's child process and its caller), so this
// is no file format and carries no version.
#include <cstring>
#include <type_traits>

#include "cad/cad_model.hpp"
#include "util/errors.hpp"

namespace asmplan {

namespace {

class Writer {
public:
    template <typename T>
    void value(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        out_.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    void text(const std::string& s) {
        value(s.size());
        out_ += s;
    }
    template <typename T>
    void values(const std::vector<T>& v) {
        value(v.size());
        if (!v.empty()) out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
    std::string take() { return std::move(out_); }

private:
    std::string out_;
};

class Reader {
public:
    explicit Reader(const std::string& in) : in_(in) {}
    template <typename T>
    T value() {
        static_assert(std::is_trivially_copyable_v<T>);
        T v{};
        need(sizeof v);
        std::memcpy(&v, in_.data() + at_, sizeof v);
        at_ += sizeof v;
        return v;
    }
    std::string text() {
        const auto n = value<std::size_t>();
        need(n);
        std::string s = in_.substr(at_, n);
        at_ += n;
        return s;
    }
    template <typename T>
    std::vector<T> values() {
        const auto n = value<std::size_t>();
        if (n > (in_.size() - at_) / sizeof(T)) fail();
        std::vector<T> v(n);
        if (n) std::memcpy(v.data(), in_.data() + at_, n * sizeof(T));
        at_ += n * sizeof(T);
        return v;
    }
    bool done() const { return at_ == in_.size(); }

private:
    void need(std::size_t n) const {
        if (n > in_.size() - at_) fail();
    }
    [[noreturn]] static void fail() { throw ParseError("the STEP reader's child process sent an assembly cut short"); }
    const std::string& in_;
    std::size_t at_ = 0;
};

}  // namespace

std::string cad_assembly_to_bytes(const CadAssembly& a) {
    Writer w;
    w.text(a.source);
    w.text(a.root_name);
    w.value(a.linear_deflection);
    w.value(a.skipped);
    w.value(a.nodes.size());
    for (const AssemblyNode& n : a.nodes) {
        w.text(n.name);
        w.text(n.path);
        w.value(n.parent);
        w.value(n.depth);
    }
    w.value(a.parts.size());
    for (const CadPart& p : a.parts) {
        w.text(p.name);
        w.text(p.instance_path);
        w.text(p.product_name);
        w.values(p.ancestors);
        w.value(p.placement);
        w.values(p.mesh.vertices);
        w.values(p.mesh.triangles);
        w.values(p.mesh.triangle_face);
        w.value(p.volume);
        w.value(p.area);
        w.value(p.local_size);
        w.value(p.planar_area);
        w.values(p.cylinders);
        w.value(p.density.has_value());
        w.value(p.density.value_or(0.0));
        w.text(p.material);
    }
    return w.take();
}

CadAssembly cad_assembly_from_bytes(const std::string& bytes) {
    Reader r(bytes);
    CadAssembly a;
    a.source = r.text();
    a.root_name = r.text();
    a.linear_deflection = r.value<double>();
    a.skipped = r.value<SkippedGeometry>();
    const auto nodes = r.value<std::size_t>();
    for (std::size_t k = 0; k < nodes && !r.done(); ++k) {
        AssemblyNode n;
        n.name = r.text();
        n.path = r.text();
        n.parent = r.value<int>();
        n.depth = r.value<int>();
        a.nodes.push_back(std::move(n));
    }
    const auto parts = r.value<std::size_t>();
    for (std::size_t k = 0; k < parts && !r.done(); ++k) {
        CadPart p;
        p.name = r.text();
        p.instance_path = r.text();
        p.product_name = r.text();
        p.ancestors = r.values<int>();
        p.placement = r.value<Placement>();
        p.mesh.vertices = r.values<Vec3>();
        p.mesh.triangles = r.values<std::array<int, 3>>();
        p.mesh.triangle_face = r.values<int>();
        p.volume = r.value<double>();
        p.area = r.value<double>();
        p.local_size = r.value<Vec3>();
        p.planar_area = r.value<double>();
        p.cylinders = r.values<CylinderFace>();
        const bool has_density = r.value<bool>();
        const double density = r.value<double>();
        if (has_density) p.density = density;
        p.material = r.text();
        a.parts.push_back(std::move(p));
    }
    if (a.nodes.size() != nodes || a.parts.size() != parts || !r.done())
        throw ParseError("the STEP reader's child process sent an assembly that does not add up");
    return a;
}

}  // namespace asmplan
