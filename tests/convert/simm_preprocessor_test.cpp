// SIMM's preprocessor: comments, macros, conditionals, includes and {} arithmetic, with
// file:line kept for every line; errors name the line.

#include <cstdio>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "convert/simm_lexer.h"
#include "convert/simm_preprocessor.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// non-empty output lines as "line:text" (blanks collapsed)
std::vector<std::string> content(const SimmPreprocessed& p) {
  std::vector<std::string> out;
  for (const SimmLine& l : p.lines) {
    std::string collapsed;
    bool blank = false;
    for (char c : l.text) {
      if (c == ' ' || c == '\t') {
        blank = !collapsed.empty();
      } else {
        if (blank) collapsed += ' ';
        blank = false;
        collapsed += c;
      }
    }
    if (!collapsed.empty()) out.push_back(std::to_string(l.where.line) + ":" + collapsed);
  }
  return out;
}

// a fresh directory inside this program's scratch directory (removed at exit)
std::string tempDir() {
  std::string pattern = test::programScratchDirectory().file("simm_pp_XXXXXX");
  REQUIRE(::mkdtemp(pattern.data()) != nullptr);
  return pattern;
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace

TEST_CASE("comments are removed, also across lines and on data lines, and line numbers are kept") {
  const SimmPreprocessed p = preprocessSimmText("a /* one */ b\n/* two\nthree */ c\nd /* x */ e /* y */\n", "t.jnt");
  CHECK(content(p) == std::vector<std::string>{"1:a b", "3:c", "4:d e"});
  CHECK(p.lines.size() == 4);
  CHECK(p.lines[2].where.file == "t.jnt");
  CHECK(p.lines[2].where.line == 3);
}

TEST_CASE("// is not a comment in SIMM files") {
  CHECK(content(preprocessSimmText("a // b\n", "t.jnt")) == std::vector<std::string>{"1:a // b"});
}

TEST_CASE("object-like macros expand to several tokens, are rescanned, and never recurse into themselves") {
  const SimmPreprocessed p = preprocessSimmText(
      "#define SHADOW_PARAMS shadow Z 0.001\n#define A B + 1\n#define B A\n#define W 2.0 /* weight */\n"
      "SHADOW_PARAMS\nA\nmarker X\t-0.17 0.0 0.0 W\nmasscenter 1 2 -W\n#undef W\nW\n",
      "t.jnt");
  CHECK(content(p) == std::vector<std::string>{"5:shadow Z 0.001", "6:A + 1", "7:marker X -0.17 0.0 0.0 2.0",
                                               "8:masscenter 1 2 -2.0", "10:W"});
}

TEST_CASE("macros are not expanded inside names that merely contain them, nor inside numbers") {
  const SimmPreprocessed p = preprocessSimmText("#define e 5\n#define f 7\n1e3 f1(e_x) f e\n", "t.jnt");
  CHECK(content(p) == std::vector<std::string>{"3:1e3 f1(e_x) 7 5"});
}

TEST_CASE("conditionals: #if with defined(), #ifdef, #ifndef, #elif, #else, nesting") {
  const std::string text =
      "#define ONE 1\n"
      "#if ONE && !defined(TWO)\nyes1\n#else\nno1\n#endif\n"
      "#ifdef TWO\nno2\n#elif ONE == 1\nyes2\n#else\nno3\n#endif\n"
      "#ifndef TWO\n#if 0\nno4\n#if 1\nno5\n#endif\n#else\nyes3\n#endif\n#endif\n"
      "#if defined ONE ? 2 * 3 > 5 : 0\nyes4\n#endif\n";
  const SimmPreprocessed p = preprocessSimmText(text, "t.jnt");
  CHECK(content(p) == std::vector<std::string>{"3:yes1", "10:yes2", "21:yes3", "25:yes4"});
  // the macros that decided the branches are reported with their values
  REQUIRE(!p.condition_macros.empty());
  CHECK(p.condition_macros[0] == std::make_pair(std::string("ONE"), std::string("1")));
  CHECK(p.condition_macros[1] == std::make_pair(std::string("TWO"), std::string("(undefined)")));
}

TEST_CASE("options defined from outside override #ifndef defaults") {
  SimmPreprocessorOptions options;
  options.defines["VARUS_VALGUS"] = "1";
  const SimmPreprocessed p =
      preprocessSimmText("#ifndef VARUS_VALGUS\n#define VARUS_VALGUS 0\n#endif\n#if VARUS_VALGUS\nvv\n#endif\n", "t.jnt", options);
  CHECK(content(p) == std::vector<std::string>{"5:vv"});
}

TEST_CASE("{expression} is evaluated after macro expansion and printed with six decimals, as SIMM does") {
  const SimmPreprocessed p = preprocessSimmText(
      "#define BODY_MASS 75.0\n#define TALUS_MASS {0.0006 * BODY_MASS}\n#define GYR {0.5 * (0.3 - -0.1)}\n"
      "mass TALUS_MASS\ninertia {TALUS_MASS * GYR * GYR}\nx {1/3} {-(2 + 4) / 4}\n",
      "t.jnt");
  // 0.0006 * 75 = 0.045 exactly in six decimals; {TALUS_MASS * GYR * GYR} = 0.045 * 0.2^2
  CHECK(content(p) == std::vector<std::string>{"4:mass 0.045000", "5:inertia 0.001800", "6:x 0.333333 -1.500000"});
  CHECK(p.rounded_expressions == 1);  // only 1/3 lost digits
}

TEST_CASE("#include reads the file relative to the including file's folder") {
  const std::string dir = tempDir();
  ::mkdir((dir + "/sub").c_str(), 0700);
  writeFile(dir + "/sub/inner.msl", "#define FROM_INNER 3\ninner line\n");
  writeFile(dir + "/sub/outer.msl", "first\n#include \"inner.msl\"\nvalue FROM_INNER\n");
  const SimmPreprocessed p = preprocessSimmFile(dir + "/sub/outer.msl");
  REQUIRE(content(p).size() == 3);
  CHECK(content(p)[1] == "2:inner line");
  CHECK(p.lines[2].where.file == dir + "/sub/inner.msl");
  CHECK(content(p)[2] == "3:value 3");
  CHECK(p.files.size() == 2);
}

TEST_CASE("CRLF line ends are blanks") {
  const SimmPreprocessed p = preprocessSimmText("a b\r\n#define X 1\r\nX\r\n", "t.jnt");
  CHECK(content(p) == std::vector<std::string>{"1:a b", "3:1"});
}

TEST_CASE("preprocessor errors name the file and line") {
  CHECK_THROWS_WITH(preprocessSimmText("a\n#if 1\nb\n", "t.jnt"),
                    Catch::Contains("t.jnt:2:") && Catch::Contains("#if without a matching #endif"));
  CHECK_THROWS_WITH(preprocessSimmText("a\n#endif\n", "t.jnt"), Catch::Contains("t.jnt:2:") && Catch::Contains("#endif without"));
  CHECK_THROWS_WITH(preprocessSimmText("#if 1\n#else\n#else\n#endif\n", "t.jnt"), Catch::Contains("t.jnt:3:"));
  CHECK_THROWS_WITH(preprocessSimmText("a\n/* open\nb\n", "t.jnt"), Catch::Contains("t.jnt:2:") && Catch::Contains("not closed"));
  CHECK_THROWS_WITH(preprocessSimmText("x\ny {1 +}\n", "t.jnt"), Catch::Contains("t.jnt:2:") && Catch::Contains("{1 +}"));
  CHECK_THROWS_WITH(preprocessSimmText("y {NOT_DEFINED * 2}\n", "t.jnt"),
                    Catch::Contains("t.jnt:1:") && Catch::Contains("NOT_DEFINED"));
  CHECK_THROWS_WITH(preprocessSimmText("\n#define F(x) x\n", "t.jnt"), Catch::Contains("t.jnt:2:") && Catch::Contains("function-like"));
  CHECK_THROWS_WITH(preprocessSimmText("#frobnicate\n", "t.jnt"), Catch::Contains("t.jnt:1:") && Catch::Contains("#frobnicate"));
  CHECK_THROWS_WITH(preprocessSimmText("#include \"nowhere.msl\"\n", "/tmp/t.jnt"),
                    Catch::Contains("/tmp/t.jnt:1:") && Catch::Contains("nowhere.msl"));
  CHECK_THROWS_WITH(preprocessSimmText("#if 1.5\n#endif\n", "t.jnt"), Catch::Contains("t.jnt:1:") && Catch::Contains("integer"));
}

TEST_CASE("an include loop is reported, not followed forever") {
  const std::string dir = tempDir();
  writeFile(dir + "/a.jnt", "#include \"a.jnt\"\n");
  CHECK_THROWS_WITH(preprocessSimmFile(dir + "/a.jnt"), Catch::Contains("a.jnt:1:") && Catch::Contains("nested deeper"));
}

TEST_CASE("SIMM numbers: C syntax accepted, Fortran 'd' exponents refused with a message") {
  const SourceLocation here{"t.jnt", 7};
  CHECK(parseSimmNumber("1e-3", here, "<x>", "v") == 1e-3);
  CHECK(parseSimmNumber("-.5", here, "<x>", "v") == -0.5);
  CHECK(parseSimmNumber("+2", here, "<x>", "v") == 2.0);
  CHECK_THROWS_WITH(parseSimmNumber("1.0d-3", here, "<x>", "v"),
                    Catch::Contains("t.jnt:7:") && Catch::Contains("Fortran") && Catch::Contains("1.0e-3"));
  CHECK_THROWS_WITH(parseSimmNumber("1.0.0", here, "<x>", "v"), Catch::Contains("is not a number"));
  CHECK_THROWS_WITH(parseSimmNumber("nan", here, "<x>", "v"), Catch::Contains("is not a number"));
}

TEST_CASE("#if arithmetic that overflows long long is an error naming the operation, not a trap") {
  // each of these is undefined behaviour in C; LLONG_MIN / -1 traps as SIGFPE on x86
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"#if (-9223372036854775807 - 1) / -1\n#endif\n", "-9223372036854775808 / -1"},
      {"#if (-9223372036854775807 - 1) % -1\n#endif\n", "-9223372036854775808 % -1"},
      {"#if 9223372036854775807 + 1\n#endif\n", "9223372036854775807 + 1"},
      {"#if 4611686018427387904 * 2\n#endif\n", "4611686018427387904 * 2"},
      {"#if 1 << 64\n#endif\n", "1 << 64"},
      {"#if -(-9223372036854775807 - 1)\n#endif\n", "0 - -9223372036854775808"},
      {"#if 99999999999999999999\n#endif\n", "outside the range of long long"},
  };
  for (const auto& [text, message] : cases) {
    INFO(text);
    CHECK_THROWS_WITH(preprocessSimmText(text, "o.jnt"), Catch::Contains("o.jnt:1") && Catch::Contains(message));
  }
  // the largest values themselves are fine
  CHECK(content(preprocessSimmText("#if 9223372036854775806 + 1 == 9223372036854775807\nyes\n#endif\n", "o.jnt")) ==
        std::vector<std::string>{"2:yes"});
}

TEST_CASE("deeply nested expressions are an error, not a stack overflow") {
  const std::string deep(100000, '(');
  CHECK_THROWS_WITH(preprocessSimmText("#if " + deep + "1\n#endif\n", "d.jnt"),
                    Catch::Contains("d.jnt:1") && Catch::Contains("nests deeper than 256 levels"));
  CHECK_THROWS_WITH(preprocessSimmText("x {" + deep + "1}\n", "d.jnt"),
                    Catch::Contains("d.jnt:1") && Catch::Contains("nests deeper than 256 levels"));
  CHECK_THROWS_WITH(preprocessSimmText("#if " + std::string(100000, '-') + "1\n#endif\n", "d.jnt"),
                    Catch::Contains("nests deeper than 256 levels"));
  // 200 levels are fine (the limit is 256)
  CHECK(content(preprocessSimmText("#if " + std::string(200, '(') + "1" + std::string(200, ')') + "\nyes\n#endif\n",
                                   "d.jnt")) == std::vector<std::string>{"2:yes"});
}

TEST_CASE("{} arithmetic that overflows a double is an error") {
  CHECK_THROWS_WITH(preprocessSimmText("x {1e308 * 10}\n", "f.jnt"),
                    Catch::Contains("f.jnt:1") && Catch::Contains("overflows"));
}

TEST_CASE("#include of a directory, a device or a FIFO is refused before reading") {
  const std::string dir = tempDir();
  const std::string fifo = dir + "/pipe.jnt";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  for (const std::string& target : {std::string("."), std::string("/dev/zero"), std::string("pipe.jnt")}) {
    INFO(target);
    writeFile(dir + "/main.jnt", "#include \"" + target + "\"\n");
    CHECK_THROWS_WITH(preprocessSimmFile(dir + "/main.jnt"),
                      Catch::Contains("main.jnt:1") && Catch::Contains("is not a regular file"));
  }
}

TEST_CASE("#include repeated beyond the total size limit is refused, naming the include") {
  // a file that includes a large one many times would multiply it without bound; with the
  // limit at 10 kB a 4 kB file may be included twice, not three times
  const std::string dir = tempDir();
  writeFile(dir + "/big.jnt", "/* " + std::string(4000, 'x') + " */\nname big\n");
  writeFile(dir + "/main.jnt", "#include \"big.jnt\"\n#include \"big.jnt\"\n#include \"big.jnt\"\n");
  SimmPreprocessorOptions options;
  options.max_included_bytes = 10000;
  CHECK_THROWS_WITH(preprocessSimmFile(dir + "/main.jnt", options),
                    Catch::Contains("main.jnt:3") && Catch::Contains("exceed 10000 bytes"));
  options.max_included_bytes = 20000;
  CHECK_NOTHROW(preprocessSimmFile(dir + "/main.jnt", options));
}
