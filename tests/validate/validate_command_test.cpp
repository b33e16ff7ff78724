// Tests of the built `myospace validate` command: the whole suite passes
// and writes a self-contained report, a broken reference fails with the case named, and
// the report renders in a headless browser.

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "png_check.h"
#include "svg_text_check.h"
#include "support/command.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

namespace fs = std::filesystem;
using namespace myospace;

namespace {

using test::CommandResult;
using test::quoted;
using test::runCommand;
// a fresh directory under the temporary directory, removed at the end
struct TemporaryDirectory {
  test::ScratchDirectory scratch{"validate"};
  const std::string path = scratch.path();
};

CommandResult runValidate(const std::string& arguments, const TemporaryDirectory& tmp) {
  return runCommand(std::string(MYOSPACE_CLI) + " validate --root " + quoted(test::sourceRoot()) + " " + arguments,
                    tmp.path + "/output.txt");
}

size_t countCaseFiles() {
  size_t n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(test::repoPath("validation/cases")))
    n += e.path().extension() == ".xml";
  return n;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool sharedDataPresent() {
  return test::fileExists(test::sharedPath("data/published/opensim46_reference_outputs/SOURCE.txt")) &&
         test::fileExists(test::sharedPath("models/opensim/Tug_of_War/Tug_of_War.osim"));
}

}  // namespace

TEST_CASE("myospace validate passes the whole suite and writes a self-contained report") {
  MYO_REQUIRE_SHARED("data/published/opensim46_reference_outputs/SOURCE.txt");
  MYO_REQUIRE_SHARED("models/opensim/Tug_of_War/Tug_of_War.osim");
  const TemporaryDirectory tmp;
  const CommandResult r = runValidate("-o " + quoted(tmp.path + "/report"), tmp);
  INFO(r.output);
  CHECK(r.status == 0);
  // no wall-time check: a timed test is flaky on a shared machine; `myospace validate`
  // prints its own time on its summary line (~90 s for the 55 cases on 2 cores, 55 s of it the two whole-body cases)
  // progress: one line per case on stderr
  const size_t cases = countCaseFiles();
  CHECK(r.output.find("[" + std::to_string(cases) + "/" + std::to_string(cases) + "]") != std::string::npos);

  // summary.csv: a header and one row per case, each passed or report-only
  const std::vector<std::string> rows = lines(test::readFile(tmp.path + "/report/summary.csv"));
  REQUIRE(rows.size() == cases + 1);
  CHECK(rows[0].rfind("case,kind,status,metric,", 0) == 0);
  for (size_t i = 1; i < rows.size(); ++i) {
    INFO(rows[i]);
    CHECK((rows[i].find(",pass,") != std::string::npos || rows[i].find(",report,") != std::string::npos));
  }

  // index.html: a summary row per case, inline SVG plots, nothing fetched from elsewhere
  const std::string html = test::readFile(tmp.path + "/report/index.html");
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  for (const fs::directory_entry& e : fs::directory_iterator(test::repoPath("validation/cases")))
    CHECK(html.find("<section id=\"" + e.path().stem().string() + "\">") != std::string::npos);
  CHECK(html.find("<svg") != std::string::npos);
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  CHECK(html.find("@import") == std::string::npos);
  CHECK(html.find(" src=") == std::string::npos);
  // the only URL is the SVG namespace name (an identifier, never fetched)
  const std::string without_namespace = std::regex_replace(html, std::regex("xmlns=\"http://www.w3.org/2000/svg\""), "");
  CHECK(without_namespace.find("http://") == std::string::npos);
  CHECK(without_namespace.find("https://") == std::string::npos);

  // every text of every plot inside its SVG, by the plots' conservative width estimate
  const std::vector<std::string> outside = test::findTextOutsideSvg(html);
  INFO(outside.size() << " texts outside their SVG; the first: " << (outside.empty() ? "" : outside.front()));
  CHECK(outside.empty());

  // each forward-simulation case links a viewer page of its motion, written beside the report
  size_t forward = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(test::repoPath("validation/cases"))) {
    if (test::readFile(e.path().string()).find("kind=\"forward_simulation\"") == std::string::npos) continue;
    ++forward;
    const std::string name = e.path().stem().string();
    INFO(name);
    CHECK(html.find("<a href=\"views/" + name + ".html\">") != std::string::npos);
    CHECK(test::readFile(tmp.path + "/report/views/" + name + ".html").rfind("<!DOCTYPE html>", 0) == 0);
  }
  CHECK(forward >= 20);
}

TEST_CASE("The report's plots keep their texts inside and draw categorical x as categories") {
  // cases that need nothing from ../shared: the Fig 5 and 7 postures (categorical x:
  // joints, variants), log axes with tolerance guides (convergence), long error titles
  const TemporaryDirectory tmp;
  const CommandResult r =
      runValidate("fig5_effort_manifold fig7_strength_variants convergence_planar_arm task_error_response -o " +
                      quoted(tmp.path + "/report"),
                  tmp);
  INFO(r.output);
  REQUIRE(test::fileExists(tmp.path + "/report/index.html"));
  const std::string html = test::readFile(tmp.path + "/report/index.html");
  const std::vector<std::string> outside = test::findTextOutsideSvg(html);
  INFO(outside.size() << " texts outside their SVG; the first: " << (outside.empty() ? "" : outside.front()));
  CHECK(outside.empty());
  // the posture plots: joints and variants by name, markers only
  const std::regex posture_plot("<svg[^>]*>\\s*<title>(error: )?settled vs minimum: joint angle[^<]*</title>[\\s\\S]*?</svg>");
  const std::regex side_plot("<svg[^>]*>\\s*<title>(error: )?shoulder side of nominal: side shortfall[^<]*</title>[\\s\\S]*?</svg>");
  size_t posture_plots = 0, side_plots = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), posture_plot); it != std::sregex_iterator(); ++it) {
    const std::string svg = it->str();
    ++posture_plots;
    CHECK(svg.find("<polyline") == std::string::npos);
    for (const char* joint : {">shoulder</text>", ">elbow</text>", ">wrist</text>"}) CHECK(svg.find(joint) != std::string::npos);
  }
  for (auto it = std::sregex_iterator(html.begin(), html.end(), side_plot); it != std::sregex_iterator(); ++it) {
    const std::string svg = it->str();
    ++side_plots;
    CHECK(svg.find("<polyline") == std::string::npos);
    CHECK(svg.find(">raised: distal_strong</text>") != std::string::npos);
    CHECK(svg.find(">lowered: proximal_strong</text>") != std::string::npos);
  }
  CHECK(posture_plots == 4);  // values and error, in fig5 and fig7
  CHECK(side_plots == 2);     // fig7 only
}

TEST_CASE("A deliberately broken reference makes myospace validate fail and name the case") {
  MYO_REQUIRE_SHARED("data/published/opensim46_reference_outputs/opensim46_millard_default_curves.csv");
  const TemporaryDirectory tmp;
  // a copy of OpenSim's Millard curves with f_L(1) = 1 changed to 1.01
  std::string reference =
      test::readFile(test::sharedPath("data/published/opensim46_reference_outputs/opensim46_millard_default_curves.csv"));
  const std::string good = "\nactive_force_length,1.0,1.0,";
  const size_t at = reference.find(good);
  REQUIRE(at != std::string::npos);
  reference.replace(at, good.size(), "\nactive_force_length,1.0,1.01,");
  std::ofstream(tmp.path + "/broken_curves.csv") << reference;
  std::ofstream(tmp.path + "/broken_millard_curves.xml")
      << "<?xml version=\"1.0\"?>\n<validation_case version=\"1\" title=\"Millard curves against a broken copy\">\n"
         "  <computation kind=\"millard_curves\"/>\n"
         "  <reference file=\"" << tmp.path << "/broken_curves.csv\" source=\"OpenSim 4.6, one value changed by a test\"/>\n"
         "  <metric kind=\"max_abs\" columns=\"y dydx\" tolerance=\"1e-6\" reason=\"as validation/cases/millard_curves.xml\"/>\n"
         "</validation_case>\n";

  const CommandResult r =
      runValidate(quoted(tmp.path + "/broken_millard_curves.xml") + " millard_curves -o " + quoted(tmp.path + "/report"), tmp);
  INFO(r.output);
  CHECK(r.status == 1);
  // the progress line of the broken case says FAIL with the size of the break; the intact case passes
  CHECK(std::regex_search(r.output, std::regex("broken_millard_curves +FAIL +max_abs = 0\\.01 > 1e-06")));
  CHECK(std::regex_search(r.output, std::regex("millard_curves +pass")));
  CHECK(r.output.find("FAILED: broken_millard_curves") != std::string::npos);
  const std::string summary = test::readFile(tmp.path + "/report/summary.csv");
  CHECK(summary.find("broken_millard_curves,millard_curves,FAIL,") != std::string::npos);
  CHECK(summary.find("\nmillard_curves,millard_curves,pass,") != std::string::npos);
}

TEST_CASE("A case that cannot be evaluated fails the suite with the case named and the reason") {
  const TemporaryDirectory tmp;
  std::ofstream(tmp.path + "/missing_reference.xml")
      << "<?xml version=\"1.0\"?>\n<validation_case version=\"1\" title=\"reference file absent\">\n"
         "  <computation kind=\"millard_curves\"/>\n"
         "  <reference file=\"" << tmp.path << "/absent.csv\" source=\"none\"/>\n"
         "  <metric kind=\"max_abs\" tolerance=\"1e-6\" reason=\"test\"/>\n</validation_case>\n";
  const CommandResult r = runValidate(quoted(tmp.path + "/missing_reference.xml") + " -o " + quoted(tmp.path + "/report"), tmp);
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK(std::regex_search(r.output, std::regex("missing_reference +ERROR +bad input: .*absent\\.csv: cannot open")));
}

TEST_CASE("An unknown case name is refused with the list of cases") {
  const TemporaryDirectory tmp;
  const CommandResult r = runValidate("no_such_case -o " + quoted(tmp.path + "/report"), tmp);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find("no case \"no_such_case\"") != std::string::npos);
  CHECK(r.output.find("millard_curves") != std::string::npos);
  CHECK_FALSE(test::fileExists(tmp.path + "/report/index.html"));
}

TEST_CASE("The report renders in headless chromium: a screenshot of the expected size that is not blank") {
  if (std::system("command -v chromium > /dev/null 2>&1") != 0) {
    if (test::runningInCi()) FAIL("chromium is not installed under CI=true (.ci/run installs it)");
    WARN("SKIPPED: chromium is not installed; the report was not rendered (apt-get install chromium)");
    return;
  }
  const TemporaryDirectory tmp;
  // the whole suite's report where ../shared is present, else the cases that need nothing else
  const std::string cases = sharedDataPresent() ? "" : "activation_step convergence_planar_arm ";
  const CommandResult r = runValidate(cases + "-o " + quoted(tmp.path + "/report"), tmp);
  INFO(r.output);
  REQUIRE(test::fileExists(tmp.path + "/report/index.html"));
  const std::string png = tmp.path + "/shot.png";
  const CommandResult shot = runCommand(
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-background-networking "
      "--disable-component-update --disable-sync --no-first-run --user-data-dir=" + quoted(tmp.path + "/chromium") +
          " --screenshot=" + quoted(png) + " --window-size=1280,2000 " + quoted("file://" + tmp.path + "/report/index.html"),
      tmp.path + "/chromium.txt");
  INFO(shot.output);
  REQUIRE(test::fileExists(png));
  const test::PngSummary s = test::summarizePng(png);
  INFO(s.error);
  REQUIRE(s.valid);
  CHECK(s.width == 1280);
  CHECK(s.height == 2000);
  if (s.decoded) {
    INFO("distinct colours " << s.distinct_colors << ", non-background pixels " << s.non_background_fraction);
    // a blank page is one colour; text, tables and plots give hundreds of anti-aliased shades
    // and cover several percent of the page (measured: ~9%)
    CHECK(s.distinct_colors >= 50);
    CHECK(s.non_background_fraction >= 0.02);
  } else {
    // without zlib: a blank 1280x2000 page compresses to a few kB; the report to ~300 kB
    CHECK(s.idat_bytes > 50000);
  }
}
