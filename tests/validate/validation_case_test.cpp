// Tests of the case file reader (validation/src/validate/validation_case.h): strict, with file:line.

#include "validate/validation_case.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "common/error.h"
#include "validate/suite.h"

using namespace myospace;
using namespace myospace::validate;

namespace {

// a case file my_case.xml in a fresh /tmp directory
struct CaseFile {
  std::string directory, path;
  explicit CaseFile(const std::string& contents) {
    char name[] = "/tmp/myospace_case_XXXXXX";
    REQUIRE(::mkdtemp(name) != nullptr);
    directory = name;
    path = directory + "/my_case.xml";
    std::ofstream(path) << contents;
  }
  ~CaseFile() {
    std::remove(path.c_str());
    ::rmdir(directory.c_str());
  }
};

const char* const kValid = R"(<?xml version="1.0"?>
<validation_case version="1" title="A case" description="What it checks">
  <computation kind="static_equilibrium">
    <muscle max_isometric_force="1000"/>
  </computation>
  <reference file="../shared/x.csv" source="OpenSim 4.6"/>
  <metric kind="relative" columns="a b" x_min="1" tolerance="1e-5" reason="printed digits"/>
</validation_case>
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

}  // namespace

TEST_CASE("A case file gives its name, computation, reference and metric") {
  const CaseFile file(kValid);
  const ValidationCase c = readValidationCase(file.path, "/repo");
  CHECK(c.name == "my_case");
  CHECK(c.title == "A case");
  CHECK(c.kind == "static_equilibrium");
  REQUIRE(c.muscle);
  CHECK(c.muscle->requireNumber("max_isometric_force") == 1000);
  CHECK(c.reference.resolved_file == "/repo/../shared/x.csv");
  CHECK(c.metric.kind == MetricKind::Relative);
  CHECK(c.metric.columns == std::vector<std::string>{"a", "b"});
  CHECK(c.metric.x_min == 1);
  CHECK(c.metric.tolerance == 1e-5);
  CHECK(c.metric.mode == CaseMode::PassFail);
}

TEST_CASE("Case file errors name file, line, element and the bad value") {
  SECTION("unknown attribute") {
    const CaseFile file(replaced(kValid, "x_min=\"1\"", "x_minimum=\"1\""));
    CHECK_THROWS_WITH(readValidationCase(file.path, "/repo"),
                      Catch::Contains(file.path + ":7: <metric kind=\"relative\">") &&
                          Catch::Contains("unknown attribute \"x_minimum\""));
  }
  SECTION("bad metric kind") {
    const CaseFile file(replaced(kValid, "kind=\"relative\"", "kind=\"mean\""));
    CHECK_THROWS_WITH(readValidationCase(file.path, "/repo"),
                      Catch::Contains(":7:") && Catch::Contains("kind = \"mean\"") && Catch::Contains("max_abs, rms"));
  }
  SECTION("a pass/fail metric without tolerance or reason") {
    const CaseFile no_tolerance(replaced(kValid, "tolerance=\"1e-5\"", ""));
    CHECK_THROWS_WITH(readValidationCase(no_tolerance.path, "/repo"), Catch::Contains("\"tolerance\""));
    const CaseFile no_reason(replaced(kValid, "reason=\"printed digits\"", ""));
    CHECK_THROWS_WITH(readValidationCase(no_reason.path, "/repo"), Catch::Contains("\"reason\""));
  }
  SECTION("a bad number") {
    const CaseFile file(replaced(kValid, "1e-5", "1e-5x"));
    CHECK_THROWS_WITH(readValidationCase(file.path, "/repo"), Catch::Contains("tolerance = \"1e-5x\" is not a finite number"));
  }
  SECTION("unknown and repeated elements") {
    const CaseFile unknown(replaced(kValid, "<metric", "<plot/><metric"));
    CHECK_THROWS_WITH(readValidationCase(unknown.path, "/repo"), Catch::Contains("unknown element <plot>"));
    const CaseFile twice(replaced(kValid, "<metric", "<reference source=\"x\"/><metric"));
    CHECK_THROWS_WITH(readValidationCase(twice.path, "/repo"), Catch::Contains("more than one <reference>"));
  }
}

TEST_CASE("A case that cannot be read becomes an error outcome naming the case, not an exception") {
  const CaseFile file(replaced(kValid, "static_equilibrium", "no_such_kind"));
  const CaseOutcome outcome = runCase(file.path, "/repo");
  CHECK(outcome.status == CaseStatus::Error);
  CHECK(outcome.spec.name == "my_case");
  CHECK_THAT(outcome.error, Catch::Contains(file.path + ":3:") && Catch::Contains("no_such_kind") &&
                                Catch::Contains("thelen_curves"));
  CHECK_FALSE(allPassed({outcome}));
}

TEST_CASE("The repository root is found from the root itself and from any directory below it") {
  const std::string root = MYOSPACE_SOURCE_ROOT;
  CHECK(findRepositoryRoot(root, "") == findRepositoryRoot(root + "/data/models", ""));
  CHECK(findRepositoryRoot(root + "/data/models/", "").find("/data") == std::string::npos);
  // nothing above /: the fallback, else empty
  CHECK(findRepositoryRoot("/", "") == "");
  CHECK(findRepositoryRoot("/", root) == root);
  const std::vector<std::string> all = findCaseFiles(findRepositoryRoot(root, ""), {});
  CHECK(all.size() >= 10);
  CHECK_THROWS_WITH(findCaseFiles(root, {"no_such_case"}), Catch::Contains("no case \"no_such_case\"") &&
                                                              Catch::Contains("thelen_curves"));
}
