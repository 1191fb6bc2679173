// TableReader: validated typed access to TOML values with unknown-key detection.
#include "rubble/app/toml_reader.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace rubble::app {

std::string formatNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

namespace {
std::string rangeText(const Range& r) {
    std::string lo = r.lo_open ? "> " + formatNumber(r.lo) : ">= " + formatNumber(r.lo);
    std::string hi = r.hi_open ? "< " + formatNumber(r.hi) : "<= " + formatNumber(r.hi);
    if (std::isinf(r.lo)) return "must be " + hi;
    if (std::isinf(r.hi)) return "must be " + lo;
    return "must be " + lo + " and " + hi;
}

/// Shortest text that reads back to the same double (the --keys listing).
std::string exactNumber(double v) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

// Appended piece by piece: GCC 12 reports a false -Wrestrict on a chain of operator+ (bug 105329).
std::string vectorText(const Eigen::Vector3d& v) {
    std::string out = "[";
    for (int i = 0; i < 3; ++i) out.append(i ? ", " : "").append(exactNumber(v[i]));
    return out.append("]");
}

template <class T, class F>
std::string listText(const std::vector<T>& items, F text) {
    std::string out = "[";
    for (std::size_t k = 0; k < items.size(); ++k) out += (k ? ", " : "") + text(items[k]);
    return out + "]";
}

std::string tripleText(const std::array<long long, 3>& t) {
    std::string out = "[";
    for (int i = 0; i < 3; ++i) out.append(i ? ", " : "").append(std::to_string(t[i]));
    return out.append("]");
}

constexpr const char* kNotSet = "(not set)";

bool inRange(double v, const Range& r) {
    if (!std::isfinite(v)) return false;
    if (r.lo_open ? !(v > r.lo) : !(v >= r.lo)) return false;
    if (r.hi_open ? !(v < r.hi) : !(v <= r.hi)) return false;
    return true;
}
}  // namespace

std::string describeValue(const toml::node& node) {
    std::ostringstream s;
    if (auto str = node.as_string()) s << '"' << str->get() << '"';
    else if (node.is_table()) s << "{...}";
    else if (auto arr = node.as_array()) s << toml::toml_formatter(*arr, toml::format_flags::none);
    else node.visit([&](auto&& v) {
        if constexpr (toml::is_value<decltype(v)>) s << v;
    });
    return s.str();
}

void KeyLog::record(const std::string& key, std::string value) {
    const auto [it, fresh] = index_.emplace(key, entries_.size());
    if (fresh) entries_.emplace_back(key, std::move(value));
    else entries_[it->second].second = std::move(value);
}

TableReader::TableReader(const toml::table* table, std::string prefix, std::string file, std::shared_ptr<KeyLog> log)
    : table_(table), prefix_(std::move(prefix)), file_(std::move(file)),
      log_(log ? std::move(log) : std::make_shared<KeyLog>()) {}

bool TableReader::has(const std::string& key) const { return table_ && table_->contains(key); }

const toml::node* TableReader::node(const std::string& key) {
    used_.insert(key);
    return table_ ? table_->get(key) : nullptr;
}

void TableReader::fail(const std::string& key, const std::string& value, const std::string& why) const {
    throw sceneError(file_, fullKey(key), value, why);
}

std::optional<double> TableReader::optionalNumber(const std::string& key, Range range) {
    const toml::node* n = node(key);
    if (!n) {
        record(key, kNotSet);
        return std::nullopt;
    }
    double v = 0.0;
    if (auto f = n->as_floating_point()) v = f->get();
    else if (auto i = n->as_integer()) v = static_cast<double>(i->get());
    else fail(key, describeValue(*n), "must be a number");
    if (!std::isfinite(v)) fail(key, describeValue(*n), "must be a finite number");
    if (!inRange(v, range)) fail(key, describeValue(*n), rangeText(range));
    record(key, exactNumber(v));
    return v;
}

double TableReader::number(const std::string& key, double fallback, Range range) {
    const double v = optionalNumber(key, range).value_or(fallback);
    record(key, exactNumber(v));
    return v;
}

long long TableReader::integer(const std::string& key, long long fallback, long long lo, long long hi) {
    const toml::node* n = node(key);
    record(key, std::to_string(fallback));
    if (!n) return fallback;
    long long v = 0;
    if (auto i = n->as_integer()) v = i->get();
    else if (auto f = n->as_floating_point(); f && std::floor(f->get()) == f->get() && std::abs(f->get()) < 9e15)
        v = static_cast<long long>(f->get());
    else fail(key, describeValue(*n), "must be an integer");
    if (v < lo || v > hi) fail(key, describeValue(*n), "must be between " + std::to_string(lo) + " and " + std::to_string(hi));
    record(key, std::to_string(v));
    return v;
}

bool TableReader::boolean(const std::string& key, bool fallback) {
    const toml::node* n = node(key);
    const bool v = n && n->as_boolean() ? n->as_boolean()->get() : fallback;
    if (n && !n->as_boolean()) fail(key, describeValue(*n), "must be true or false");
    record(key, v ? "true" : "false");
    return v;
}

std::string TableReader::string(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
    const toml::node* n = node(key);
    record(key, '"' + fallback + '"');
    if (!n) return fallback;
    auto s = n->as_string();
    if (!s) fail(key, describeValue(*n), "must be a string");
    record(key, '"' + s->get() + '"');
    if (!allowed.empty()) {
        for (const auto& a : allowed)
            if (a == s->get()) return a;
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(key, describeValue(*n), "must be one of " + list);
    }
    return s->get();
}

namespace {
bool toVector3(const toml::node& n, Eigen::Vector3d& out) {
    auto arr = n.as_array();
    if (!arr || arr->size() != 3) return false;
    for (std::size_t k = 0; k < 3; ++k) {
        const toml::node& e = *arr->get(k);
        if (auto f = e.as_floating_point()) out[k] = f->get();
        else if (auto i = e.as_integer()) out[k] = static_cast<double>(i->get());
        else return false;
        if (!std::isfinite(out[k])) return false;
    }
    return true;
}
}  // namespace

Eigen::Vector3d TableReader::vector3(const std::string& key, const Eigen::Vector3d& fallback) {
    const toml::node* n = node(key);
    record(key, vectorText(fallback));
    if (!n) return fallback;
    Eigen::Vector3d v;
    if (!toVector3(*n, v)) fail(key, describeValue(*n), "must be an array of three finite numbers");
    record(key, vectorText(v));
    return v;
}

std::vector<Eigen::Vector3d> TableReader::vectorList(const std::string& key) {
    const toml::node* n = node(key);
    std::vector<Eigen::Vector3d> out;
    record(key, "[]");
    if (!n) return out;
    auto arr = n->as_array();
    if (!arr) fail(key, describeValue(*n), "must be an array of [x, y, z] arrays");
    for (std::size_t k = 0; k < arr->size(); ++k) {
        Eigen::Vector3d v;
        if (!toVector3(*arr->get(k), v))
            fail(key + "[" + std::to_string(k) + "]", describeValue(*arr->get(k)), "must be an array of three finite numbers");
        out.push_back(v);
    }
    record(key, listText(out, vectorText));
    return out;
}

std::vector<double> TableReader::numberList(const std::string& key, Range range) {
    const toml::node* n = node(key);
    std::vector<double> out;
    record(key, "[]");
    if (!n) return out;
    auto arr = n->as_array();
    if (!arr) fail(key, describeValue(*n), "must be an array of numbers");
    for (std::size_t k = 0; k < arr->size(); ++k) {
        const toml::node& e = *arr->get(k);
        double v = 0.0;
        if (auto f = e.as_floating_point()) v = f->get();
        else if (auto i = e.as_integer()) v = static_cast<double>(i->get());
        else fail(key + "[" + std::to_string(k) + "]", describeValue(e), "must be a number");
        if (!std::isfinite(v)) fail(key + "[" + std::to_string(k) + "]", describeValue(e), "must be a finite number");
        if (!inRange(v, range)) fail(key + "[" + std::to_string(k) + "]", describeValue(e), rangeText(range));
        out.push_back(v);
    }
    record(key, listText(out, exactNumber));
    return out;
}

std::vector<std::array<long long, 3>> TableReader::indexTriples(const std::string& key) {
    const toml::node* n = node(key);
    std::vector<std::array<long long, 3>> out;
    record(key, "[]");
    if (!n) return out;
    auto arr = n->as_array();
    if (!arr) fail(key, describeValue(*n), "must be an array of [i, j, k] index triples");
    for (std::size_t k = 0; k < arr->size(); ++k) {
        auto t = arr->get(k)->as_array();
        std::array<long long, 3> tri{};
        bool ok = t && t->size() == 3;
        for (std::size_t c = 0; ok && c < 3; ++c) {
            auto i = t->get(c)->as_integer();
            ok = i != nullptr;
            if (ok) tri[c] = i->get();
        }
        if (!ok) fail(key + "[" + std::to_string(k) + "]", describeValue(*arr->get(k)), "must be three integer indices");
        out.push_back(tri);
    }
    record(key, listText(out, tripleText));
    return out;
}

std::array<long long, 3> TableReader::integerTriple(const std::string& key, const std::array<long long, 3>& fallback,
                                                    long long lo, long long hi) {
    const toml::node* n = node(key);
    record(key, tripleText(fallback));
    if (!n) return fallback;
    auto arr = n->as_array();
    std::array<long long, 3> out{};
    bool ok = arr && arr->size() == 3;
    for (std::size_t c = 0; ok && c < 3; ++c) {
        auto i = arr->get(c)->as_integer();
        ok = i != nullptr;
        if (ok) out[c] = i->get();
    }
    if (!ok) fail(key, describeValue(*n), "must be three integers [i, j, k]");
    for (long long v : out)
        if (v < lo || v > hi)
            fail(key, describeValue(*n), "each entry must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    record(key, tripleText(out));
    return out;
}

TableReader TableReader::table(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return TableReader(nullptr, fullKey(key), file_, log_);
    auto t = n->as_table();
    if (!t) fail(key, describeValue(*n), "must be a table");
    return TableReader(t, fullKey(key), file_, log_);
}

std::vector<TableReader> TableReader::tableArray(const std::string& key) {
    const toml::node* n = node(key);
    std::vector<TableReader> out;
    if (!n) return out;
    auto arr = n->as_array();
    if (!arr || !arr->is_array_of_tables()) fail(key, describeValue(*n), "must be an array of tables ([[" + fullKey(key) + "]])");
    for (std::size_t k = 0; k < arr->size(); ++k)
        out.emplace_back(arr->get(k)->as_table(), fullKey(key) + "." + std::to_string(k), file_, log_);
    return out;
}

void TableReader::finish() const {
    if (!table_) return;
    for (const auto& [k, v] : *table_) {
        const std::string key(k.str());
        if (!used_.count(key)) fail(key, describeValue(v), "unknown key");
    }
}

namespace {

SceneError parseError(const std::string& file, const toml::parse_error& e) {
    std::ostringstream msg;
    msg << file << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    return SceneError(msg.str());
}

}  // namespace

toml::table readTomlFile(const std::string& file) {
    if (!std::filesystem::exists(file)) throw SceneError(file + ": no such file");
    try {
        return toml::parse_file(file);
    } catch (const toml::parse_error& e) {
        throw parseError(file, e);
    }
}

toml::table parseToml(std::string_view text, const std::string& file) {
    try {
        return toml::parse(text, file);
    } catch (const toml::parse_error& e) {
        throw parseError(file, e);
    }
}

}  // namespace rubble::app
