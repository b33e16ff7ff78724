// Tests of the built `myospace view` and `myospace run --view`: the page is written, loads
// nothing from the network, renders in headless chromium without console errors, shows
// the arm in different places at two times; bad input is refused with nothing written.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "png_check.h"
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
  test::ScratchDirectory scratch{"view"};
  const std::string path = scratch.path();
};

std::string cli() { return MYOSPACE_CLI; }

// the planar arm's reach with a push, simulated once per test into tmp, with its page
void runReachPush(const TemporaryDirectory& tmp) {
  const CommandResult r = runCommand(cli() + " run " + quoted(test::repoPath("data/scenarios/reach_push.xml")) + " -q -o " +
                                         quoted(tmp.path + "/reach_push.csv") + " --view",
                                     tmp.path + "/run.txt");
  INFO(r.output);
  REQUIRE(r.status == 0);
  REQUIRE(test::fileExists(tmp.path + "/reach_push.html"));
}

bool haveChromium() { return std::system("command -v chromium > /dev/null 2>&1") == 0; }

std::string chromium(const TemporaryDirectory& tmp) {
  // swiftshader: WebGL in software, as on a machine without a GPU
  return "timeout 120 chromium --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader "
         "--disable-background-networking --disable-component-update --disable-sync --no-first-run "
         "--enable-logging=stderr --v=0 --user-data-dir=" +
         quoted(tmp.path + "/chromium");
}

}  // namespace

TEST_CASE("run --view writes a self-contained page that loads no external URL") {
  const TemporaryDirectory tmp;
  runReachPush(tmp);
  const std::string html = test::readFile(tmp.path + "/reach_push.html");
  // every URL in the file: only the two that three.js carries as text and never loads
  // (the XHTML namespace name of createElementNS, a paper cited in a shader comment) and
  // the authors' credits in OrbitControls.js's comment
  const std::set<std::string> allowed{"http://www.w3.org/1999/xhtml", "https://graphics.stanford.edu/papers/envmap/envmap.pdf"};
  // (std::regex recurses per character: not on a 1 MB page)
  for (size_t at = html.find("http"); at != std::string::npos; at = html.find("http", at + 4)) {
    const size_t colon = html.compare(at, 7, "http://") == 0 ? at + 4 : html.compare(at, 8, "https://") == 0 ? at + 5 : 0;
    if (!colon) continue;
    size_t end = colon + 3;
    while (end < html.size() && std::string("\"' )\\<>`").find(html[end]) == std::string::npos) ++end;
    const std::string found = html.substr(at, end - at);
    // or an author's home page in a comment line of OrbitControls.js (" * @author name / URL")
    const size_t line = html.rfind('\n', at) + 1;
    const std::string before = html.substr(line, at - line);
    const bool author_comment = std::regex_match(before, std::regex("\\s*\\*\\s*@author [^/]*/ "));
    INFO("URL in the page: " << found << " after \"" << before << "\"");
    CHECK((allowed.count(found) == 1 || author_comment));
  }
  // and the markup outside the scripts references no file at all
  std::string markup;
  for (size_t at = 0;;) {
    const size_t open = html.find("<script>", at);
    markup += html.substr(at, open == std::string::npos ? std::string::npos : open - at);
    if (open == std::string::npos) break;
    const size_t close = html.find("</script>", open);
    REQUIRE(close != std::string::npos);
    at = close + 9;
  }
  CHECK(markup.size() < 10000);
  CHECK(markup.find("src=") == std::string::npos);
  CHECK(markup.find("<link") == std::string::npos);
  CHECK(markup.find("@import") == std::string::npos);
  CHECK(html.find("window.MYO_VIEW = {\"mode\":\"recorded\"") != std::string::npos);
  // the scenario's 5 N push is drawn during its window [1.5, 1.6) s, in the frames of that time
  CHECK(html.find(",5,0,0]]}") != std::string::npos);
}

TEST_CASE("The page renders in headless chromium with the arm elsewhere at two times and no console errors") {
  if (!haveChromium()) {
    if (test::runningInCi()) FAIL("chromium is not installed under CI=true (.ci/run installs it)");
    WARN("SKIPPED: chromium is not installed; the view was not rendered (apt-get install chromium)");
    return;
  }
  const TemporaryDirectory tmp;
  runReachPush(tmp);
  const std::string page = "file://" + tmp.path + "/reach_push.html";
  // the page honours #t=: paused at that time; the hand moves from (0.113, 0.595) to (0.172, 0.540) m in [0, 1] s
  test::PngSummary shots[2];
  const char* times[2] = {"0", "1"};
  for (int k = 0; k < 2; ++k) {
    const std::string png = tmp.path + "/shot" + std::to_string(k) + ".png";
    const CommandResult r = runCommand(chromium(tmp) + " --screenshot=" + quoted(png) + " --window-size=1200,700 " +
                                           quoted(page + "#t=" + times[k]),
                                       tmp.path + "/chromium" + std::to_string(k) + ".txt");
    INFO(r.output);
    REQUIRE(test::fileExists(png));
    // console messages are logged as CONSOLE(line); an exception as "Uncaught ..."
    CHECK(r.output.find("Uncaught") == std::string::npos);
    CHECK(r.output.find(":CONSOLE(") == std::string::npos);
    shots[k] = test::summarizePng(png);
    INFO(shots[k].error);
    REQUIRE(shots[k].valid);
    CHECK(shots[k].width == 1200);
    CHECK(shots[k].height == 700);
  }
  const CommandResult dom = runCommand(chromium(tmp) + " --dump-dom " + quoted(page + "#t=1"), tmp.path + "/dom.txt");
  // the page marks itself ready after drawing, and names any script error in data-error
  const size_t body = dom.output.find("<body");
  REQUIRE(body != std::string::npos);
  const std::string body_tag = dom.output.substr(body, dom.output.find('>', body) - body + 1);
  INFO(body_tag);
  CHECK(body_tag.find("data-state=\"ready\"") != std::string::npos);
  CHECK(body_tag.find("data-error") == std::string::npos);
  if (!shots[0].decoded || !shots[1].decoded) {
    WARN("SKIPPED pixel comparison: the screenshots could not be decoded (no zlib)");
    return;
  }
  // pixels of the 3D stage (the left 1200 - 380 - 1 px; the side panel differs by its
  // clock, slider and cursors) that differ between the two times: the arm's bodies and
  // muscles moved. Measured ~2% of the stage; a stage that did not change differs in none.
  const int stage_width = 1200 - 381;
  long differing = 0, stage = 0;
  for (int y = 40; y < 660; ++y)  // below the status line, above the hint line
    for (int x = 0; x < stage_width; ++x) {
      ++stage;
      differing += shots[0].pixels[static_cast<size_t>(y) * 1200 + x] != shots[1].pixels[static_cast<size_t>(y) * 1200 + x];
    }
  const double fraction = static_cast<double>(differing) / static_cast<double>(stage);
  INFO("differing stage pixels: " << differing << " of " << stage << " (" << fraction << ")");
  CHECK(fraction > 0.005);
  // and the stage is drawn at all: many colours (shading of bones, muscles, grid)
  CHECK(shots[1].distinct_colors >= 50);
}

TEST_CASE("myospace view from a trajectory and a model with bad input refused and nothing written") {
  const TemporaryDirectory tmp;
  runReachPush(tmp);
  const std::string csv = tmp.path + "/reach_push.csv";
  const std::string model = test::repoPath("data/models/planar_arm_distal_strong.xml");
  SECTION("--model, --plot and -o") {
    const CommandResult r = runCommand(cli() + " view " + quoted(csv) + " --model " + quoted(model) +
                                           " --plot shoulder.q,elbow.q -o " + quoted(tmp.path + "/v.html"),
                                       tmp.path + "/out.txt");
    INFO(r.output);
    CHECK(r.status == 0);
    const std::string html = test::readFile(tmp.path + "/v.html");
    CHECK(html.find("{\"name\":\"shoulder.q\"") != std::string::npos);
    CHECK(html.find("{\"name\":\"elbow.q\"") != std::string::npos);
    CHECK(html.find("{\"name\":\"hand.error\"") == std::string::npos);
  }
  SECTION("an unknown plot column is named") {
    const CommandResult r = runCommand(cli() + " view " + quoted(csv) + " --model " + quoted(model) +
                                           " --plot shoulder.qq -o " + quoted(tmp.path + "/v.html"),
                                       tmp.path + "/out.txt");
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find("\"shoulder.qq\" is not a column") != std::string::npos);
    CHECK(r.output.find("shoulder.q, shoulder.u") != std::string::npos);
    CHECK_FALSE(test::fileExists(tmp.path + "/v.html"));
  }
  SECTION("neither or both of --model and --scenario") {
    const CommandResult r = runCommand(cli() + " view " + quoted(csv), tmp.path + "/out.txt");
    CHECK(r.status == 2);
    CHECK(r.output.find("--model MODEL, or --scenario") != std::string::npos);
    CHECK_FALSE(test::fileExists(tmp.path + "/reach_push.html.tmp"));
  }
  SECTION("a trajectory of another model") {
    const CommandResult r = runCommand(cli() + " view " + quoted(csv) + " --model " +
                                           quoted(test::repoPath("data/models/elbow_wrap.xml")) + " -o " +
                                           quoted(tmp.path + "/v.html"),
                                       tmp.path + "/out.txt");
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find("is it this model's trajectory?") != std::string::npos);
    CHECK_FALSE(test::fileExists(tmp.path + "/v.html"));
  }
  SECTION("three.js missing: the package is named") {
    const CommandResult r = runCommand("MYOSPACE_THREE_JS_DIR=" + quoted(tmp.path + "/none") + " " + cli() + " view " +
                                           quoted(csv) + " --model " + quoted(model) + " -o " + quoted(tmp.path + "/v.html"),
                                       tmp.path + "/out.txt");
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find("libjs-three") != std::string::npos);
    CHECK_FALSE(test::fileExists(tmp.path + "/v.html"));
  }
  SECTION("the output onto the trajectory is refused") {
    const CommandResult r =
        runCommand(cli() + " view " + quoted(csv) + " --model " + quoted(model) + " -o " + quoted(csv), tmp.path + "/out.txt");
    CHECK(r.status == 2);
    CHECK(test::readFile(csv).size() > 1000);
  }
}
