// SPDX-License-Identifier: Apache-2.0
#include "io/product_store.hpp"

#include <fmt/format.h>

#include <map>

#include "io/product_json.hpp"
#include "io/workcell_json.hpp"
#include "util/errors.hpp"
#include "model/validation.hpp"
#include "util/suggest.hpp"

namespace asmplan {

namespace {

const char* matrix_kind_of_interference = "interference";

}  // namespace

void ProductStore::init(const std::string& location, int version) {
    const Dialect dialect = is_postgresql_location(location) ? Dialect::PostgreSQL : Dialect::SQLite;
    const StoreSchema& schema = store_schema(dialect);
    schema.before_create(location);
    Database db(location, Database::Mode::Create);
    schema.prepare_new(db);
    Transaction t(db);
    schema.start_new(db);
    const auto& steps = schema.migrations();
    for (int v = 0; v < version && v < static_cast<int>(steps.size()); ++v) db.exec(steps[static_cast<std::size_t>(v)]);
    schema.set_version(db, version);
    t.commit();
}

ProductStore::ProductStore(const std::string& location, bool writable)
    : db_(
          [&]() -> const std::string& {
              store_schema(is_postgresql_location(location) ? Dialect::PostgreSQL : Dialect::SQLite).before_open(location);
              return location;
          }(),
          writable ? Database::Mode::ReadWrite : Database::Mode::ReadOnly),
      schema_(store_schema(db_.dialect())) {
    // The database is identified before anything in it is changed.
    const int version = schema_.version(db_);
    const std::string& name = db_.path();
    if (version < 0)
        throw DatabaseError(
            fmt::format("{}: schema version {} is not one asmplan writes; refusing to migrate it", name, version));
    if (version > store_schema_version)
        throw DatabaseError(
            fmt::format("{}: schema version {} was written by a newer asmplan; this build reads up to "
                        "version {}",
                        name, version, store_schema_version));
    schema_.after_open(db_);
    if (version < store_schema_version) {
        if (!writable)
            throw DatabaseError(
                fmt::format("{}: schema version {} is older than {}; a writing command (e.g. `asmplan db "
                            "import-resources {} data/resources/catalogue.json`) migrates it",
                            name, version, store_schema_version, name));
        migrate();
    }
}

void ProductStore::migrate() {
    schema_.begin_migration(db_);
    {
        Transaction t(db_);
        // Read again under the writer's lock: another process may have migrated meanwhile.
        const auto& steps = schema_.migrations();
        for (std::size_t v = static_cast<std::size_t>(schema_.version(db_)); v < steps.size(); ++v) db_.exec(steps[v]);
        schema_.check_references(db_);
        schema_.set_version(db_, static_cast<int>(steps.size()));
        t.commit();
    }
    schema_.end_migration(db_);
}

int ProductStore::schema_version() { return schema_.version(db_); }

bool ProductStore::is_empty() {
    Statement s =
        db_.prepare("SELECT (SELECT count(*) FROM products) + (SELECT count(*) FROM resources) + (SELECT count(*) FROM plans)");
    return s.step() && s.integer(0) == 0;
}

bool ProductStore::has_product(const std::string& name) {
    Statement s = db_.prepare("SELECT 1 FROM products WHERE name = ?");
    s.bind(1, name);
    return s.step();
}

std::int64_t ProductStore::product_id(const std::string& name) {
    Statement s = db_.prepare("SELECT id FROM products WHERE name = ?");
    s.bind(1, name);
    if (!s.step()) {
        // At most ten names: a database of thousands of products must not make a 100 KB message.
        std::string names;
        const auto products = list_products();
        std::vector<std::string> all;
        all.reserve(products.size());
        for (const auto& product : products) all.push_back(product.name);
        for (std::size_t k = 0; k < products.size() && k < 10; ++k) names += (names.empty() ? "" : ", ") + products[k].name;
        if (products.size() > 10) names += fmt::format(" and {} more; `asmplan db list {}` lists them", products.size() - 10, db_.path());
        throw DatabaseError(fmt::format("{}: no product named '{}'{} (products: {})", db_.path(), name, did_you_mean(name, all),
                                        names.empty() ? "none" : names));
    }
    return s.integer(0);
}

void ProductStore::import_product(const Product& product, const ImportOptions& options) {
    require_valid(product);
    Transaction t(db_);
    int rows = 0;
    auto wrote = [&] {
        ++rows;
        if (options.after_row) options.after_row(rows);
    };
    std::int64_t replaced = 0;  // the product being replaced, renamed aside until the new one is in
    bool keep_plans = true;
    if (has_product(product.name)) {
        if (!options.replace)
            throw RequestError(FieldMessage({fmt::format("{}: a product named '{}' already exists (set ", db_.path(), product.name),
                                             FieldName{"replace"}, " to overwrite it)"}));
        replaced = product_id(product.name);
        Statement count_parts = db_.prepare("SELECT COUNT(*) FROM parts WHERE product_id = ?");
        count_parts.bind(1, replaced);
        count_parts.step();
        const std::int64_t old_parts = count_parts.integer(0);
        Statement count_plans = db_.prepare("SELECT COUNT(*) FROM plans WHERE product_id = ?");
        count_plans.bind(1, replaced);
        count_plans.step();
        const std::int64_t plans = count_plans.integer(0);
        // A saved plan is a sequence of the old parts: it still fits a product of as many parts.
        keep_plans = old_parts == product.size();
        if (plans && !keep_plans && !options.drop_plans)
            throw RequestError(FieldMessage({fmt::format("{}: replacing '{}' would lose its {} saved plan(s): they order {} parts, the new "
                                                         "product has {} (set ",
                                                         db_.path(), product.name, plans, old_parts, product.size()),
                                             FieldName{"drop_plans"}, " to replace it and delete them)"}));
        Statement aside = db_.prepare("UPDATE products SET name = ? WHERE id = ?");
        aside.bind(1, fmt::format("{} (being replaced {})", product.name, replaced)).bind(2, replaced).run();
    }
    Statement ins = db_.prepare("INSERT INTO products (name, description, provenance) VALUES (?, ?, ?) RETURNING id");
    const std::int64_t pid =
        ins.bind(1, product.name).bind(2, product.description).bind(3, product.provenance.dump()).insert_returning_id();
    wrote();
    Statement part = db_.prepare(
        "INSERT INTO parts (product_id, part_no, name, type, count, base, operation, mass, shape, length, breadth, "
        "height, diameter, fastener_type, specification, head_type, head_size_1, head_size_2) VALUES "
        "(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    Statement dir = db_.prepare("INSERT INTO part_directions (product_id, part_no, rank, direction) VALUES (?, ?, ?, ?)");
    Statement mount = db_.prepare("INSERT INTO part_mounting (product_id, part_no, item, x, y, z) VALUES (?, ?, ?, ?, ?, ?)");
    Statement find_tool = db_.prepare("SELECT id FROM resources WHERE name = ?");
    Statement add_tool = db_.prepare("INSERT INTO resources (name, kind) VALUES (?, 'tool') RETURNING id");
    Statement tool = db_.prepare("INSERT INTO part_tools (product_id, part_no, rank, resource_id) VALUES (?, ?, ?, ?)");
    for (std::size_t k = 0; k < product.parts.size(); ++k) {
        const Part& p = product.parts[k];
        const PartAttributes& a = p.attributes;
        part.bind(1, pid).bind(2, p.id).bind(3, p.name).bind(4, std::string(to_string(p.type))).bind(5, p.count)
            .bind(6, p.base ? 1 : 0).bind(7, p.operation).bind(8, a.mass).bind(9, a.shape).bind(10, a.length)
            .bind(11, a.breadth).bind(12, a.height).bind(13, a.diameter).bind(14, a.fastener_type)
            .bind(15, a.specification).bind(16, a.head_type).bind(17, a.head_size_1).bind(18, a.head_size_2);
        part.run();
        wrote();
        for (std::size_t d = 0; d < p.directions.size(); ++d) {
            dir.bind(1, pid).bind(2, p.id).bind(3, static_cast<int>(d)).bind(4, std::string(to_string(p.directions[d]))).run();
            wrote();
        }
        for (std::size_t item = 0; item < p.mounting.size(); ++item) {
            const auto& at = p.mounting[item];
            mount.bind(1, pid).bind(2, p.id).bind(3, static_cast<int>(item + 1)).bind(4, at[0]).bind(5, at[1]).bind(6, at[2]).run();
            wrote();
        }
        for (std::size_t r = 0; r < p.tools.size(); ++r) {
            find_tool.bind(1, p.tools[r]);
            std::int64_t rid = 0;
            if (find_tool.step()) {
                rid = find_tool.integer(0);
                find_tool.reset();
            } else {
                find_tool.reset();
                if (!options.add_tools)
                    throw DatabaseError(fmt::format("{}: parts[{}].tools[{}]: unknown tool reference '{}': no such "
                                                    "resource in the database (import a catalogue with `asmplan db "
                                                    "import-resources`, or pass --add-tools)",
                                                    db_.path(), k, r, p.tools[r]));
                rid = add_tool.bind(1, p.tools[r]).insert_returning_id();
            }
            tool.bind(1, pid).bind(2, p.id).bind(3, static_cast<int>(r)).bind(4, rid).run();
            wrote();
        }
    }
    Statement matrix = db_.prepare("INSERT INTO matrices (product_id, kind, direction) VALUES (?, ?, ?)");
    Statement rel = db_.prepare("INSERT INTO relations (product_id, kind, direction, i, j, value) VALUES (?, ?, ?, ?, ?, ?)");
    auto put = [&](const char* kind, const std::string& direction, const auto& m) {
        matrix.bind(1, pid).bind(2, kind).bind(3, direction).run();
        for (std::size_t i = 0; i < m.size(); ++i)
            for (std::size_t j = 0; j < m[i].size(); ++j)
                if (m[i][j] != 0) {
                    rel.bind(1, pid).bind(2, kind).bind(3, direction).bind(4, static_cast<int>(i + 1))
                        .bind(5, static_cast<int>(j + 1)).bind(6, static_cast<double>(m[i][j])).run();
                    wrote();
                }
    };
    put("precedence", "", product.precedence);
    put("stability", "", product.stability);
    if (!product.contact.empty()) put("contact", "", product.contact);
    for (const auto& [d, m] : product.interference) put(matrix_kind_of_interference, std::string(to_string(d)), m);
    if (product.transition_cost) put("transition", "", *product.transition_cost);
    if (product.shell) {
        db_.prepare("INSERT INTO shells (product_id, model) VALUES (?, ?)")
            .bind(1, pid)
            .bind(2, shell_to_json(*product.shell).dump())
            .run();
        wrote();
    }
    Statement sub = db_.prepare("INSERT INTO subassemblies (product_id, sub_no, name, kind) VALUES (?, ?, ?, ?)");
    Statement member = db_.prepare("INSERT INTO subassembly_parts (product_id, sub_no, rank, part_no) VALUES (?, ?, ?, ?)");
    for (std::size_t s = 0; s < product.subassemblies.size(); ++s) {
        sub.bind(1, pid).bind(2, static_cast<int>(s + 1)).bind(3, product.subassemblies[s].name)
            .bind(4, std::string(to_string(product.subassemblies[s].kind))).run();
        for (std::size_t k = 0; k < product.subassemblies[s].parts.size(); ++k) {
            member.bind(1, pid).bind(2, static_cast<int>(s + 1)).bind(3, static_cast<int>(k))
                .bind(4, product.subassemblies[s].parts[k]).run();
            wrote();
        }
    }
    if (replaced) {
        // The saved plans (when they still fit) and the workcell move to the new product.
        for (const char* table : {"plans", "workcells"}) {
            if (std::string(table) == "plans" && !keep_plans) continue;  // dropped with the old product
            Statement move = db_.prepare(fmt::format("UPDATE {} SET product_id = ? WHERE product_id = ?", table));
            move.bind(1, pid).bind(2, replaced).run();
        }
        Statement del = db_.prepare("DELETE FROM products WHERE id = ?");
        del.bind(1, replaced).run();
    }
    t.commit();
}

Product ProductStore::load_product(const std::string& name) {
    // One snapshot: a product replaced meanwhile is read whole, before or after.
    Transaction snapshot(db_, Transaction::Kind::Read);
    const std::int64_t pid = product_id(name);
    Product p;
    p.source = fmt::format("{} (product '{}')", db_.path(), name);
    {
        Statement s = db_.prepare("SELECT name, description, provenance FROM products WHERE id = ?");
        s.bind(1, pid);
        s.step();
        p.name = s.text(0);
        p.description = s.text(1);
        p.provenance = nlohmann::json::parse(s.text(2));
    }
    {
        Statement s = db_.prepare(
            "SELECT part_no, name, type, count, base, operation, mass, shape, length, breadth, height, diameter, "
            "fastener_type, specification, head_type, head_size_1, head_size_2 FROM parts WHERE product_id = ? ORDER "
            "BY part_no");
        s.bind(1, pid);
        while (s.step()) {
            Part part;
            part.id = static_cast<int>(s.integer(0));
            part.name = s.text(1);
            part.type = s.text(2) == "fastener" ? PartType::Fastener : PartType::Functional;
            part.count = static_cast<int>(s.integer(3));
            part.base = s.integer(4) != 0;
            part.operation = s.text(5);
            PartAttributes& a = part.attributes;
            a.mass = s.optional_real(6);
            a.shape = s.optional_text(7);
            a.length = s.optional_real(8);
            a.breadth = s.optional_real(9);
            a.height = s.optional_real(10);
            a.diameter = s.optional_real(11);
            a.fastener_type = s.optional_text(12);
            a.specification = s.optional_text(13);
            a.head_type = s.optional_text(14);
            a.head_size_1 = s.optional_real(15);
            a.head_size_2 = s.optional_real(16);
            p.parts.push_back(std::move(part));
        }
    }
    const auto n = p.parts.size();
    auto part_at = [&](std::int64_t no) -> Part& {
        if (no < 1 || static_cast<std::size_t>(no) > n)
            throw DatabaseError(fmt::format("{}: part {} referenced but not defined", p.source, no));
        return p.parts[static_cast<std::size_t>(no - 1)];
    };
    {
        Statement s = db_.prepare("SELECT part_no, direction FROM part_directions WHERE product_id = ? ORDER BY part_no, rank");
        s.bind(1, pid);
        while (s.step()) part_at(s.integer(0)).directions.push_back(*parse_direction(s.text(1)));
    }
    {
        Statement s = db_.prepare("SELECT part_no, x, y, z FROM part_mounting WHERE product_id = ? ORDER BY part_no, item");
        s.bind(1, pid);
        while (s.step()) part_at(s.integer(0)).mounting.push_back({s.real(1), s.real(2), s.real(3)});
    }
    {
        Statement s = db_.prepare(
            "SELECT t.part_no, r.name FROM part_tools t JOIN resources r ON r.id = t.resource_id WHERE t.product_id = ? "
            "ORDER BY t.part_no, t.rank");
        s.bind(1, pid);
        while (s.step()) part_at(s.integer(0)).tools.push_back(s.text(1));
    }
    std::map<std::pair<std::string, std::string>, RealMatrix> matrices;
    {
        Statement s = db_.prepare("SELECT kind, direction FROM matrices WHERE product_id = ?");
        s.bind(1, pid);
        while (s.step()) matrices[{s.text(0), s.text(1)}] = RealMatrix(n, std::vector<double>(n, 0.0));
        Statement r = db_.prepare("SELECT kind, direction, i, j, value FROM relations WHERE product_id = ?");
        r.bind(1, pid);
        while (r.step()) {
            auto& m = matrices.at({r.text(0), r.text(1)});
            const auto i = r.integer(2), j = r.integer(3);
            part_at(i);
            part_at(j);
            m[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(j - 1)] = r.real(4);
        }
    }
    auto to_int = [](const RealMatrix& m) {
        IntMatrix out(m.size());
        for (std::size_t i = 0; i < m.size(); ++i)
            for (double v : m[i]) out[i].push_back(static_cast<int>(v));
        return out;
    };
    for (const auto& [key, m] : matrices) {
        const auto& [kind, direction] = key;
        if (kind == "precedence") p.precedence = to_int(m);
        else if (kind == "stability") p.stability = to_int(m);
        else if (kind == "contact") p.contact = to_int(m);
        else if (kind == "interference") p.interference[*parse_direction(direction)] = to_int(m);
        else if (kind == "transition") p.transition_cost = m;
    }
    if (p.precedence.empty()) p.precedence.assign(n, std::vector<int>(n, 0));
    if (p.stability.empty()) p.stability.assign(n, std::vector<int>(n, 0));
    {
        Statement shell = db_.prepare("SELECT model FROM shells WHERE product_id = ?");
        shell.bind(1, pid);
        if (shell.step()) p.shell = shell_from_json(nlohmann::json::parse(shell.text(0)), p.source, p.size());
        Statement s = db_.prepare("SELECT sub_no, name, kind FROM subassemblies WHERE product_id = ? ORDER BY sub_no");
        s.bind(1, pid);
        Statement m = db_.prepare("SELECT part_no FROM subassembly_parts WHERE product_id = ? AND sub_no = ? ORDER BY rank");
        while (s.step()) {
            Subassembly sub;
            sub.name = s.text(1);
            const std::string kind = s.text(2);
            sub.kind = kind == "axial" ? SubassemblyKind::Axial : kind == "radial" ? SubassemblyKind::Radial
                                                                                   : SubassemblyKind::Unspecified;
            m.bind(1, pid).bind(2, s.integer(0));
            while (m.step()) sub.parts.push_back(static_cast<int>(m.integer(0)));
            m.reset();
            p.subassemblies.push_back(std::move(sub));
        }
    }
    require_valid(p);
    return p;
}

std::vector<ProductSummary> ProductStore::list_products() {
    std::vector<ProductSummary> out;
    Statement s = db_.prepare(
        "SELECT p.name, p.description, (SELECT count(*) FROM parts WHERE product_id = p.id), "
        "(SELECT count(*) FROM plans WHERE product_id = p.id) FROM products p ORDER BY p.name");
    while (s.step())
        out.push_back({s.text(0), s.text(1), static_cast<int>(s.integer(2)), static_cast<int>(s.integer(3))});
    return out;
}

void ProductStore::import_resources(const ResourceCatalogue& catalogue, bool replace) {
    Transaction t(db_);
    Statement find = db_.prepare("SELECT id FROM resources WHERE name = ?");
    Statement ins = db_.prepare(
        "INSERT INTO resources (name, kind, type, max_opening, gripping_force, fingers, tip_type, shape, size_1, "
        "size_2, actuation, assembly_type, preference, cup_diameter) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    Statement upd = db_.prepare(
        "UPDATE resources SET kind = ?2, type = ?3, max_opening = ?4, gripping_force = ?5, fingers = ?6, tip_type = "
        "?7, shape = ?8, size_1 = ?9, size_2 = ?10, actuation = ?11, assembly_type = ?12, preference = ?13, "
        "cup_diameter = ?14 WHERE name = ?1");
    for (const Resource& r : catalogue.resources) {
        find.bind(1, r.name);
        const bool exists = find.step();
        find.reset();
        if (exists && !replace)
            throw DatabaseError(fmt::format("{}: resource '{}' already exists (use --replace to update it)", db_.path(), r.name));
        Statement& s = exists ? upd : ins;
        s.bind(1, r.name).bind(2, std::string(to_string(r.kind))).bind(3, r.type).bind(4, r.max_opening)
            .bind(5, r.gripping_force).bind(6, r.fingers).bind(7, r.tip_type).bind(8, r.shape).bind(9, r.size_1)
            .bind(10, r.size_2).bind(11, r.actuation).bind(12, r.assembly_type).bind(13, r.preference)
            .bind(14, r.cup_diameter);
        s.run();
    }
    t.commit();
}

ResourceCatalogue ProductStore::load_resources() {
    ResourceCatalogue c;
    c.source = db_.path();
    Statement s = db_.prepare(
        "SELECT name, kind, type, max_opening, gripping_force, fingers, tip_type, shape, size_1, size_2, actuation, "
        "assembly_type, preference, cup_diameter FROM resources ORDER BY id");
    while (s.step()) {
        Resource r;
        r.name = s.text(0);
        r.kind = s.text(1) == "gripper" ? ResourceKind::Gripper : ResourceKind::Tool;
        r.type = s.text(2);
        r.max_opening = s.optional_real(3);
        r.gripping_force = s.optional_real(4);
        if (!s.is_null(5)) r.fingers = static_cast<int>(s.integer(5));
        r.tip_type = s.optional_text(6);
        r.shape = s.optional_text(7);
        r.size_1 = s.optional_real(8);
        r.size_2 = s.optional_real(9);
        r.actuation = s.optional_text(10);
        r.assembly_type = s.optional_text(11);
        if (!s.is_null(12)) r.preference = static_cast<int>(s.integer(12));
        r.cup_diameter = s.optional_real(13);
        c.resources.push_back(std::move(r));
    }
    return c;
}

void ProductStore::set_part_tools(const std::string& product, const std::vector<std::vector<std::string>>& tools) {
    const std::int64_t pid = product_id(product);
    Transaction t(db_);
    Statement del = db_.prepare("DELETE FROM part_tools WHERE product_id = ?");
    del.bind(1, pid).run();
    Statement find = db_.prepare("SELECT id FROM resources WHERE name = ?");
    Statement ins = db_.prepare("INSERT INTO part_tools (product_id, part_no, rank, resource_id) VALUES (?, ?, ?, ?)");
    for (std::size_t k = 0; k < tools.size(); ++k)
        for (std::size_t r = 0; r < tools[k].size(); ++r) {
            find.bind(1, tools[k][r]);
            if (!find.step())
                throw DatabaseError(fmt::format("{}: unknown tool reference '{}' for part {}", db_.path(), tools[k][r], k + 1));
            const std::int64_t rid = find.integer(0);
            find.reset();
            ins.bind(1, pid).bind(2, static_cast<int>(k + 1)).bind(3, static_cast<int>(r)).bind(4, rid).run();
        }
    t.commit();
}

void ProductStore::save_workcell(const std::string& product, const Workcell& cell) {
    const std::int64_t pid = product_id(product);
    Transaction t(db_);
    Statement s = db_.prepare(
        "INSERT INTO workcells (product_id, name, layout) VALUES (?, ?, ?) ON CONFLICT (product_id) DO UPDATE SET name = "
        "excluded.name, layout = excluded.layout");
    s.bind(1, pid).bind(2, cell.name).bind(3, workcell_to_json(cell).dump()).run();
    t.commit();
}

std::optional<Workcell> ProductStore::load_workcell(const std::string& product) {
    const std::int64_t pid = product_id(product);
    Statement s = db_.prepare("SELECT layout FROM workcells WHERE product_id = ?");
    s.bind(1, pid);
    if (!s.step()) return std::nullopt;
    return parse_workcell(s.text(0), fmt::format("{} (workcell of '{}')", db_.path(), product));
}

}  // namespace asmplan
