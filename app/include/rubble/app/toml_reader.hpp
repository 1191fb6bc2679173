// Typed, validated reads from one TOML table that remember which keys were used, so that unknown
// keys (typos) are refused with the file and the full dotted key, and that log every key queried
// with its resolved value (`rubble run SCENE --keys`).
#pragma once

#include "rubble/app/scene_error.hpp"

#include <Eigen/Core>
#include <toml++/toml.h>

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace rubble::app {

/// Closed or open bounds for a number; a violated bound is reported as "must be > 0" etc.
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false, hi_open = false;
    static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
    static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
    static Range closed(double a, double b) { return {a, b, false, false}; }
    static Range open(double a, double b) { return {a, b, true, true}; }
};

/// Every key a reader and the readers it hands out queried, as the full dotted key (array-of-tables
/// entries numbered: `fem.materials.0.fc`) with its value as resolved: the file's or an override's,
/// else the default (TOML-like text; "(not set)" for an optional key without a default). In the
/// order first read; a key read again keeps its place and takes the later value.
class KeyLog {
public:
    void record(const std::string& key, std::string value);
    const std::vector<std::pair<std::string, std::string>>& entries() const { return entries_; }

private:
    std::vector<std::pair<std::string, std::string>> entries_;
    std::map<std::string, std::size_t> index_;
};

class TableReader {
public:
    /// `log` collects the keys read (a fresh one when null); sub-readers share their parent's.
    TableReader(const toml::table* table, std::string prefix, std::string file, std::shared_ptr<KeyLog> log = nullptr);

    bool has(const std::string& key) const;
    double number(const std::string& key, double fallback, Range range = {});
    std::optional<double> optionalNumber(const std::string& key, Range range = {});
    long long integer(const std::string& key, long long fallback, long long lo, long long hi);
    bool boolean(const std::string& key, bool fallback);
    std::string string(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed = {});
    Eigen::Vector3d vector3(const std::string& key, const Eigen::Vector3d& fallback);
    std::vector<Eigen::Vector3d> vectorList(const std::string& key);
    std::vector<double> numberList(const std::string& key, Range range = {});
    std::vector<std::array<long long, 3>> indexTriples(const std::string& key);
    /// [i, j, k] of integers, each in [lo, hi].
    std::array<long long, 3> integerTriple(const std::string& key, const std::array<long long, 3>& fallback, long long lo,
                                           long long hi);
    TableReader table(const std::string& key);  ///< sub-table (empty reader if absent)
    std::vector<TableReader> tableArray(const std::string& key);

    /// Throws for the first key that was never read.
    void finish() const;
    [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& why) const;
    std::string fullKey(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
    const std::string& file() const { return file_; }
    /// The keys this reader and its sub-readers have read so far.
    const KeyLog& keys() const { return *log_; }

private:
    const toml::node* node(const std::string& key);
    void record(const std::string& key, std::string value) { log_->record(fullKey(key), std::move(value)); }
    const toml::table* table_;
    std::string prefix_, file_;
    std::set<std::string> used_;
    std::shared_ptr<KeyLog> log_;
};

/// Parses a TOML file; a missing file or a syntax error is a SceneError naming the file (and line:column).
toml::table readTomlFile(const std::string& file);
/// TOML text named `file` in messages; throws SceneError "FILE:LINE:COLUMN: WHY".
toml::table parseToml(std::string_view text, const std::string& file);

/// A number as messages show it (shortest default stream form: 12, 0.05, 1e-06).
std::string formatNumber(double v);

/// TOML rendering of a node's value for messages.
std::string describeValue(const toml::node& node);

}  // namespace rubble::app
