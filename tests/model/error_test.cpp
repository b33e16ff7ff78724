// Tests of common/error.h: InputError's location() and detail(), from a SourceLocation or
// from a message that begins with "file:line: " (what the Python module's
// myospace.InputError carries as file, line and message).

#include "common/error.h"

#include "support/test_support.h"

using namespace myospace;

TEST_CASE("InputError built from a SourceLocation keeps it and the message without the prefix") {
  const InputError e(SourceLocation{"dir/arm.xml", 12}, "<body name=\"b\">", "mass \"heavy\" is not a number");
  CHECK(std::string(e.what()) == "dir/arm.xml:12: <body name=\"b\">: mass \"heavy\" is not a number");
  CHECK(e.location().file == "dir/arm.xml");
  CHECK(e.location().line == 12);
  CHECK(e.detail() == "<body name=\"b\">: mass \"heavy\" is not a number");

  const InputError no_line(SourceLocation{"arm.xml", 0}, "", "cannot open");
  CHECK(no_line.location().file == "arm.xml");
  CHECK(no_line.location().line == 0);
  CHECK(no_line.detail() == "cannot open");
}

TEST_CASE("InputError from a message finds a leading file:line: prefix") {
  const InputError e("s.xml:4: <time end=\"x\">: \"x\" is not a number");
  CHECK(e.location().file == "s.xml");
  CHECK(e.location().line == 4);
  CHECK(e.detail() == "<time end=\"x\">: \"x\" is not a number");

  // a file name with a colon, then the first ":<digits>: "
  const InputError colon("a:b.xml:7: bad");
  CHECK(colon.location().file == "a:b.xml");
  CHECK(colon.location().line == 7);
  CHECK(colon.detail() == "bad");
}

TEST_CASE("InputError from a message without a location has none") {
  for (const char* message : {"--at x=1: expected coord=value", "output file \"a.csv\": cannot write",
                              ":3: no file", "f.xml:0: line zero", "f.xml:12 no space", "f.xml:12:no space",
                              "first line\nf.xml:3: on the second"}) {
    const InputError e(message);
    CHECK(e.location().file.empty());
    CHECK(e.location().line == 0);
    CHECK(e.detail() == message);
  }
}
