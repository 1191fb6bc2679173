// The analysis input table (issue "Analysis", item 1): named columns in any order, comments, optional
// probability; every bad input refused with the file and the row (and line) named.
#include "rubble/analysis/case_table_csv.hpp"
#include "rubble/analysis/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace rubble::analysis;

CaseTable parse(const std::string& text) {
    std::istringstream in(text);
    return parseCaseTableCsv(in, "cases.csv");
}

/// The InputError message of parsing `text`, or "" if it parsed.
std::string refusal(const std::string& text) {
    try {
        parse(text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(AnalysisCaseTable, ReadsNamedColumnsInAnyOrder) {
    const CaseTable t = parse(
        "# SYNTHETIC test rows\n"
        "d_column,extra,h,v,rho,d_wall,drift_ratio_rear\r\n"
        "0.02, x ,2.5,4.0,1800,0.003,0.004\r\n"
        "\n"
        "0.5,y,5.9,12,1790.5,0.01,+0.03\n");
    ASSERT_EQ(t.cases.size(), 2u);
    EXPECT_FALSE(t.has_probability);
    EXPECT_EQ(t.cases[0].v, 4.0);
    EXPECT_EQ(t.cases[0].h, 2.5);
    EXPECT_EQ(t.cases[0].rho, 1800.0);
    EXPECT_EQ(t.cases[0].drift_ratio_rear, 0.004);
    EXPECT_EQ(t.cases[0].d_wall, 0.003);
    EXPECT_EQ(t.cases[0].d_column, 0.02);
    EXPECT_EQ(t.cases[0].probability, 1.0);
    EXPECT_EQ(t.cases[1].drift_ratio_rear, 0.03);
    EXPECT_EQ(t.cases[1].id, "row 2");
    EXPECT_EQ(t.cases[1].source, "cases.csv: row 2 (line 5)");
    EXPECT_EQ(t.notes, (std::vector<std::string>{"SYNTHETIC test rows"})) << "the comment above the header is kept";
}

TEST(AnalysisCaseTable, ReadsTheOptionalProbability) {
    const CaseTable t = parse("v,h,rho,drift_ratio_rear,d_wall,d_column,probability\n3,2,1800,0.001,0,0,0.25\n");
    EXPECT_TRUE(t.has_probability);
    EXPECT_EQ(t.cases[0].probability, 0.25);
}

TEST(AnalysisCaseTable, MissingColumnIsRefusedNamingTheHeader) {
    const std::string m = refusal("# comment\nv,h,rho,drift_ratio_rear,d_wall\n3,2,1800,0.001,0\n");
    EXPECT_NE(m.find("cases.csv: line 2 (header)"), std::string::npos) << m;
    EXPECT_NE(m.find("missing column 'd_column'"), std::string::npos) << m;
}

TEST(AnalysisCaseTable, NanResponseIsRefusedNamingTheRow) {
    const std::string m = refusal("v,h,rho,drift_ratio_rear,d_wall,d_column\n3,2,1800,0.001,0,0\n4,2,1800,0.001,nan,0\n");
    EXPECT_NE(m.find("cases.csv: row 2 (line 3): d_wall = nan: not a finite number"), std::string::npos) << m;
}

TEST(AnalysisCaseTable, SpeedOutsideTheSampledRangeIsRefusedNamingTheRow) {
    const std::string m = refusal("v,h,rho,drift_ratio_rear,d_wall,d_column\n3,2,1800,0.001,0,0\n14,2,1800,0.001,0,0\n");
    EXPECT_NE(m.find("cases.csv: row 2 (line 3): v = 14: outside the sampled range [1, 12] m/s"), std::string::npos) << m;
    const std::string low = refusal("v,h,rho,drift_ratio_rear,d_wall,d_column\n0.5,2,1800,0.001,0,0\n");
    EXPECT_NE(low.find("row 1 (line 2): v = 0.5"), std::string::npos) << low;
}

TEST(AnalysisCaseTable, OtherBadRowsAreRefusedNamingTheRow) {
    const std::string header = "v,h,rho,drift_ratio_rear,d_wall,d_column\n";
    EXPECT_NE(refusal(header + "3,6.5,1800,0.001,0,0\n").find("row 1 (line 2): h = 6.5: outside the sampled range"),
              std::string::npos);
    EXPECT_NE(refusal(header + "3,2,-5,0.001,0,0\n").find("row 1 (line 2): rho = -5"), std::string::npos);
    EXPECT_NE(refusal(header + "3,2,1800,inf,0,0\n").find("row 1 (line 2): drift_ratio_rear = inf"), std::string::npos);
    EXPECT_NE(refusal(header + "3,2,1800,0.001,0\n").find("row 1 (line 2): 5 fields, but the header has 6"),
              std::string::npos);
    EXPECT_NE(refusal(header + "3,2,1800,abc,0,0\n").find("row 1 (line 2): drift_ratio_rear = 'abc': not a number"),
              std::string::npos);
    EXPECT_NE(refusal(header + "3,2,1800,,0,0\n").find("row 1 (line 2): drift_ratio_rear = '': not a number"),
              std::string::npos);
    EXPECT_NE(refusal("v,h,rho,drift_ratio_rear,d_wall,d_column,probability\n3,2,1800,0,0,0,-0.1\n")
                  .find("row 1 (line 2): probability = -0.1"),
              std::string::npos);
    EXPECT_NE(refusal(header).find("cases.csv: no cases"), std::string::npos);
    EXPECT_NE(refusal("# only a comment\n").find("cases.csv: empty table"), std::string::npos);
}

TEST(AnalysisCaseTable, MissingFileIsRefusedNamingIt) {
    try {
        readCaseTableCsv("/nonexistent/cases.csv");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/cases.csv: cannot open"), std::string::npos) << e.what();
    }
}

}  // namespace

namespace {

TEST(AnalysisCaseTable, RunSummaryFieldsAreNamedAsInTheJson) {
    ImpactCase c;
    c.source = "runs/0007/summary.json";
    c.v = 14.0;
    c.h = 3.0;
    c.rho = 1800.0;
    try {
        validateImpactCase(c, {}, FieldNaming::summary_json);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("runs/0007/summary.json: sample.v = 14: outside the sampled range"),
                  std::string::npos) << e.what();
    }
    c.v = 5.0;
    c.d_column = std::nan("");
    try {
        validateImpactCase(c, {}, FieldNaming::summary_json);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("response.d_column = nan"), std::string::npos) << e.what();
    }
}

}  // namespace
