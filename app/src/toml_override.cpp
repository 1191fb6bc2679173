// --set key=value: dotted-path assignment into a TOML document.
#include "rubble/app/scene_loader.hpp"
#include "rubble/app/scene_error.hpp"

#include <algorithm>
#include <cctype>

namespace rubble::app {

namespace {
std::vector<std::string> splitPath(const std::string& path) {
    std::vector<std::string> parts;
    std::string cur;
    for (char c : path) {
        if (c == '.') {
            parts.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    parts.push_back(cur);
    return parts;
}

bool isIndex(const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

/// A table holding the value under "v": TOML syntax if it parses, else the text as a string.
toml::table parseValue(const std::string& text) {
    try {
        return toml::parse("v = " + text);
    } catch (const toml::parse_error&) {
        toml::table t;
        t.insert("v", text);
        return t;
    }
}
}  // namespace

void applyOverride(toml::table& root, const std::string& assignment, const std::string& file) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw sceneError(file, "--set " + assignment, "", "expected key=value");
    const std::string key = assignment.substr(0, eq);
    const std::vector<std::string> parts = splitPath(key);
    toml::node* cur = &root;
    for (std::size_t p = 0; p + 1 < parts.size(); ++p) {
        const std::string& seg = parts[p];
        if (auto t = cur->as_table()) {
            if (seg.empty()) throw sceneError(file, key, "", "empty segment in the key");
            if (!t->contains(seg)) t->insert(seg, toml::table{});
            cur = t->get(seg);
        } else if (auto a = cur->as_array(); a && isIndex(seg)) {
            const std::size_t idx = std::stoul(seg);
            if (idx >= a->size())
                throw sceneError(file, key, "", "index " + seg + " is past the end of an array of " + std::to_string(a->size()));
            cur = a->get(idx);
        } else {
            throw sceneError(file, key, "", "'" + seg + "' is not a table or an array index here");
        }
    }
    const std::string& last = parts.back();
    toml::table holder = parseValue(assignment.substr(eq + 1));
    toml::node& value = *holder.get("v");
    if (auto t = cur->as_table()) {
        if (last.empty()) throw sceneError(file, key, "", "empty segment in the key");
        value.visit([&](auto&& v) { t->insert_or_assign(last, std::move(v)); });
    } else if (auto a = cur->as_array(); a && isIndex(last) && std::stoul(last) < a->size()) {
        const auto at = a->begin() + static_cast<std::ptrdiff_t>(std::stoul(last));
        value.visit([&](auto&& v) { a->replace(at, std::move(v)); });
    } else {
        throw sceneError(file, key, "", "'" + last + "' cannot be assigned here");
    }
}

}  // namespace rubble::app
