// CSV reader of the analysis input table (issue "Analysis", item 1): named columns, rows checked at once.
#include "rubble/analysis/case_table_csv.hpp"

#include "rubble/analysis/input_error.hpp"

#include <array>
#include <charconv>
#include <fstream>
#include <optional>
#include <string_view>

namespace rubble::analysis {

namespace {

constexpr std::array<std::string_view, 6> kRequired{"v", "h", "rho", "drift_ratio_rear", "d_wall", "d_column"};

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        fields.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
        if (comma == std::string_view::npos) return fields;
        start = comma + 1;
    }
}

/// The whole field as a double ("nan" and "inf" read as such, so that validation names them), or nothing.
std::optional<double> parseNumber(std::string_view text) {
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

bool isBlankOrComment(std::string_view line) {
    const std::string_view t = trim(line);
    return t.empty() || t.front() == '#';
}

}  // namespace

CaseTable parseCaseTableCsv(std::istream& in, const std::string& file, const SampledRange& range) {
    std::string line;
    std::size_t line_number = 0;
    bool have_header = false;
    std::vector<std::string> notes;
    while (std::getline(in, line)) {
        ++line_number;
        if (!isBlankOrComment(line)) {
            have_header = true;
            break;
        }
        std::string_view note = trim(line);
        if (!note.empty()) notes.emplace_back(trim(note.substr(1)));
    }
    if (!have_header) throw InputError(file + ": empty table: expected a header v,h,rho,drift_ratio_rear,d_wall,d_column");
    const std::string header_where = file + ": line " + std::to_string(line_number) + " (header)";
    const std::vector<std::string_view> header = splitFields(line);
    auto columnOf = [&](std::string_view name) -> std::optional<std::size_t> {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == name) return i;
        return std::nullopt;
    };
    std::array<std::size_t, 6> column{};
    for (std::size_t k = 0; k < kRequired.size(); ++k) {
        const auto c = columnOf(kRequired[k]);
        if (!c)
            throw InputError(header_where + ": missing column '" + std::string(kRequired[k]) +
                             "' (need v,h,rho,drift_ratio_rear,d_wall,d_column and optionally probability)");
        column[k] = *c;
    }
    const std::optional<std::size_t> probability_column = columnOf("probability");

    CaseTable table;
    table.has_probability = probability_column.has_value();
    table.notes = std::move(notes);
    std::size_t row = 0;
    while (std::getline(in, line)) {
        ++line_number;
        if (isBlankOrComment(line)) continue;
        ++row;
        const std::string where = file + ": row " + std::to_string(row) + " (line " + std::to_string(line_number) + ")";
        const std::vector<std::string_view> fields = splitFields(line);
        if (fields.size() != header.size())
            throw InputError(where + ": " + std::to_string(fields.size()) + " fields, but the header has " +
                             std::to_string(header.size()));
        auto number = [&](std::size_t index, std::string_view name) {
            const auto value = parseNumber(fields[index]);
            if (!value)
                throw InputError(where + ": " + std::string(name) + " = '" + std::string(fields[index]) + "': not a number");
            return *value;
        };
        ImpactCase c;
        c.source = where;
        c.id = "row " + std::to_string(row);
        c.v = number(column[0], "v");
        c.h = number(column[1], "h");
        c.rho = number(column[2], "rho");
        c.drift_ratio_rear = number(column[3], "drift_ratio_rear");
        c.d_wall = number(column[4], "d_wall");
        c.d_column = number(column[5], "d_column");
        if (probability_column) c.probability = number(*probability_column, "probability");
        validateImpactCase(c, range, FieldNaming::csv);
        table.cases.push_back(std::move(c));
    }
    if (table.cases.empty()) throw InputError(file + ": no cases: the table has a header but no rows");
    return table;
}

CaseTable readCaseTableCsv(const std::filesystem::path& file, const SampledRange& range) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string() + ": cannot open the file");
    return parseCaseTableCsv(in, file.string(), range);
}

}  // namespace rubble::analysis
