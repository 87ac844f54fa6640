// The sl2glsl command line: flags, exit status, and what it prints.
#include <gtest/gtest.h>

#include <cstring>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Result {
    int status;
    std::string output;  // stdout and stderr together
};

// Runs sl2glsl with `args` (already shell-quoted where needed).
Result sl2glsl(const std::string& args, const std::string& stdinFile = "") {
    std::string cmd = std::string("'") + SL2GLSL + "' " + args + " 2>&1";
    if (!stdinFile.empty()) cmd += " < '" + stdinFile + "'";
    Result r{-1, ""};
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
    int st = pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return r;
}

class Sl2glslTest : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("sl2glsl_test_" + std::to_string(::getpid()) + "_" +
                                           testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_ / "inc");
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& text) {
        fs::path p = dir_ / name;
        std::ofstream(p) << text;
        return p.string();
    }
    fs::path dir_;
};

const char* kPlastic =
    "surface simple(float Kd = 0.8; color tint = color(1, 0.5, 0.25);)\n"
    "{\n"
    "    normal Nf = faceforward(normalize(N), I);\n"
    "    Oi = Os;\n"
    "    Ci = Os * Cs * tint * Kd * diffuse(Nf);\n"
    "}\n";

TEST_F(Sl2glslTest, ValidShaderChecksQuietlyWithStatusZero) {
    Result r = sl2glsl("--check '" + write("simple.sl", kPlastic) + "'");
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.output, "");
}

TEST_F(Sl2glslTest, ErrorsAreLocatedWithSourceLineAndCaretAndStatusOne) {
    std::string file = write("bad.sl", "surface bad()\n{\n    Ci = nothere;\n}\n");
    Result r = sl2glsl("--check '" + file + "'");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find(file + ":3:10: error: use of undeclared identifier 'nothere'\n"
                                   "    Ci = nothere;\n"
                                   "         ^\n"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("1 error generated."), std::string::npos);
}

TEST_F(Sl2glslTest, UnreadableInputIsStatusTwo) {
    Result r = sl2glsl("--check '" + (dir_ / "missing.sl").string() + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("cannot read"), std::string::npos) << r.output;
    Result d = sl2glsl("--check '" + dir_.string() + "'");
    EXPECT_EQ(d.status, 2);
    EXPECT_NE(d.output.find("is a directory"), std::string::npos) << d.output;
}

TEST_F(Sl2glslTest, BadUsageIsStatusTwo) {
    EXPECT_EQ(sl2glsl("--no-such-flag x.sl").status, 2);
    EXPECT_EQ(sl2glsl("").status, 2);  // no input file
    EXPECT_EQ(sl2glsl("-Wfoo x.sl").status, 2);
}

TEST_F(Sl2glslTest, WerrorTurnsWarningsIntoErrorsAndWSilencesThem) {
    // An unknown texture option is a warning.
    std::string file = write("warn.sl",
                             "surface warn(string map = \"a.tex\")\n{\n"
                             "    Ci = color texture(map, s, t, \"bluur\", 0.1);\n}\n");
    Result plain = sl2glsl("--check '" + file + "'");
    EXPECT_EQ(plain.status, 0);
    EXPECT_NE(plain.output.find("warning: unknown option 'bluur'"), std::string::npos) << plain.output;
    Result werror = sl2glsl("--check -Werror '" + file + "'");
    EXPECT_EQ(werror.status, 1);
    EXPECT_NE(werror.output.find("error: unknown option 'bluur'"), std::string::npos) << werror.output;
    Result quiet = sl2glsl("--check -w '" + file + "'");
    EXPECT_EQ(quiet.status, 0);
    EXPECT_EQ(quiet.output, "");
}

TEST_F(Sl2glslTest, DefinesUndefinesAndIncludePaths) {
    write("inc/tint.h", "#define TINT color(1, 0, 0)\n");
    std::string file = write("macros.sl",
                             "#include <tint.h>\n"
                             "#ifndef WANTED\n#error WANTED is not defined\n#endif\n"
                             "#ifdef SHADETREE\n#error SHADETREE is still defined\n#endif\n"
                             "surface macros() { Ci = TINT * WANTED; }\n");
    std::string inc = "-I '" + (dir_ / "inc").string() + "' ";
    Result ok = sl2glsl("--check " + inc + "-D WANTED=2 -U SHADETREE '" + file + "'");
    EXPECT_EQ(ok.status, 0) << ok.output;
    Result attached = sl2glsl("--check -I'" + (dir_ / "inc").string() + "' -DWANTED -USHADETREE '" + file + "'");
    EXPECT_EQ(attached.status, 0) << attached.output;
    Result missingDefine = sl2glsl("--check " + inc + "-U SHADETREE '" + file + "'");
    EXPECT_EQ(missingDefine.status, 1);
    EXPECT_NE(missingDefine.output.find("WANTED is not defined"), std::string::npos) << missingDefine.output;
    Result noInclude = sl2glsl("--check -D WANTED -U SHADETREE '" + file + "'");
    EXPECT_EQ(noInclude.status, 1);
    EXPECT_NE(noInclude.output.find("tint.h"), std::string::npos) << noInclude.output;
}

TEST_F(Sl2glslTest, StandardInputIsReadForDash) {
    std::string file = write("simple.sl", kPlastic);
    Result r = sl2glsl("--info -", file);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("surface \"simple\""), std::string::npos) << r.output;
    std::string bad = write("bad.sl", "surface bad() { Ci = 1 +; }\n");
    Result e = sl2glsl("--check -", bad);
    EXPECT_EQ(e.status, 1);
    EXPECT_NE(e.output.find("<stdin>:1:"), std::string::npos) << e.output;
}

TEST_F(Sl2glslTest, InfoListsEveryParameter) {
    std::string file = write("simple.sl", kPlastic);
    Result r = sl2glsl("--info '" + file + "'");
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.output,
              "surface \"simple\"\n"
              "    \"Kd\" \"parameter uniform float\"\n"
              "        Default value: 0.8\n"
              "    \"tint\" \"parameter uniform color\"\n"
              "        Default value: color (1, 0.5, 0.25)\n");
}

TEST_F(Sl2glslTest, OutputFolderGetsTheReflection) {
    std::string file = write("simple.sl", kPlastic);
    fs::path out = dir_ / "out" / "nested";
    Result r = sl2glsl("--reflect -o '" + out.string() + "' '" + file + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    std::ifstream in(out / "simple.json");
    std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(json.find("\"name\": \"simple\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"type\": \"surface\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"Kd\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"defaultValue\": 0.8"), std::string::npos) << json;
    // The globals the shader reads, with those diffuse() reads for it.
    for (const char* g : {"\"Cs\"", "\"I\"", "\"N\"", "\"Os\"", "\"P\""})
        EXPECT_NE(json.find(g), std::string::npos) << g << json;
    EXPECT_FALSE(fs::exists(out / "simple.json.tmp"));
    // A shader with errors writes nothing.
    std::string bad = write("bad.sl", "surface bad() { Ci = nothere; }\n");
    EXPECT_EQ(sl2glsl("--reflect -o '" + out.string() + "' '" + bad + "'").status, 1);
    EXPECT_FALSE(fs::exists(out / "bad.json"));
    EXPECT_FALSE(fs::exists(out / "bad.frag.glsl"));
}

// More values than the prelude holds (64) is an error, and a longer array a warning, of the
// checker: status 1 (or 1 under -Werror), no file written, and --check says the same.
TEST_F(Sl2glslTest, ValuesBeyondThePreludesArraysAreTheCheckersErrorsAndWarnings) {
    std::string values;
    for (int i = 0; i <= 64; ++i) values += ", " + std::to_string(i);  // 65 values, one past the limit
    std::string file = write("big.sl", "surface big()\n{\n    Ci = spline(s" + values + ");\n}\n");
    fs::path out = dir_ / "out";
    Result r = sl2glsl("--reflect --dot -o '" + out.string() + "' '" + file + "'");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find(file + ":3:10: error: 'spline' takes at most 64 values here"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("1 error generated."), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "files were written";
    Result checked = sl2glsl("--check '" + file + "'");
    EXPECT_EQ(checked.status, 1) << checked.output;
    EXPECT_NE(checked.output.find(file + ":3:10: error: 'spline' takes at most 64 values here"), std::string::npos)
        << checked.output;

    // Reading a 65-element array, spline() warns that it uses the first 64.
    std::string array = write("array.sl", "surface array()\n{\n    float w[65];\n    Ci = spline(s, w);\n}\n");
    Result warned = sl2glsl("-o '" + out.string() + "' '" + array + "'");
    EXPECT_EQ(warned.status, 0) << warned.output;
    EXPECT_NE(warned.output.find("warning: only the first 64 values"), std::string::npos) << warned.output;
    EXPECT_TRUE(fs::exists(out / "array.frag.glsl"));
    fs::remove_all(out);
    Result werror = sl2glsl("-Werror -o '" + out.string() + "' '" + array + "'");
    EXPECT_EQ(werror.status, 1) << werror.output;
    EXPECT_NE(werror.output.find("error: only the first 64 values"), std::string::npos) << werror.output;
    EXPECT_FALSE(fs::exists(out)) << "files were written";
    Result checkedWerror = sl2glsl("--check -Werror '" + array + "'");
    EXPECT_EQ(checkedWerror.status, 1) << checkedWerror.output;
    EXPECT_NE(checkedWerror.output.find("error: only the first 64 values"), std::string::npos) << checkedWerror.output;
}

// Without flags: one GLSL file per stage in the current folder; --spirv adds
// the validated modules, --dot the shade tree.
TEST_F(Sl2glslTest, WritesEveryStageAndOnRequestSpirvAndDot) {
    std::string file = write("simple.sl", kPlastic);
    Result r = sl2glsl("-o '" + (dir_ / "glsl").string() + "' '" + file + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir_ / "glsl" / "simple.frag.glsl"));
    EXPECT_TRUE(fs::exists(dir_ / "glsl" / "simple.comp.glsl"));
    EXPECT_FALSE(fs::exists(dir_ / "glsl" / "simple.comp.spv"));
    EXPECT_FALSE(fs::exists(dir_ / "glsl" / "simple.json"));

    r = sl2glsl("--spirv -O --dot -o '" + (dir_ / "spv").string() + "' '" + file + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    for (const char* f : {"simple.frag.spv", "simple.comp.spv"}) {
        std::ifstream in(dir_ / "spv" / f, std::ios::binary);
        std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        ASSERT_GE(bytes.size(), 20u) << f;
        uint32_t magic = 0;
        std::memcpy(&magic, bytes.data(), 4);
        EXPECT_EQ(magic, 0x07230203u) << f;  // SPIR-V's magic number, little-endian
    }
    std::ifstream dot(dir_ / "spv" / "simple.dot");
    std::string text((std::istreambuf_iterator<char>(dot)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.rfind("digraph", 0), 0u) << text;
    EXPECT_EQ(sl2glsl("-O0 --spirv -o '" + (dir_ / "spv0").string() + "' '" + file + "'").status, 0);
}

}  // namespace

// Several sources in one command (a build's way to share glslang's start-up): each is compiled
// and written on its own, one that fails writes nothing and does not stop the others, and the
// exit status is the worst of them.
TEST_F(Sl2glslTest, SeveralSourcesAreEachCompiledOnTheirOwn) {
    const std::string good = write("simple.sl", kPlastic);
    const std::string bad = write("bad.sl", "surface bad()\n{\n    Ci = nothere;\n}\n");
    const std::string other = write("other.sl", "surface other() { Ci = Cs; }\n");
    const fs::path out = dir_ / "out";
    Result r = sl2glsl("--spirv -o '" + out.string() + "' '" + good + "' '" + bad + "' '" + other + "'");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find(bad + ":3:10: error: use of undeclared identifier 'nothere'"), std::string::npos) << r.output;
    for (const char* f : {"simple.frag.glsl", "simple.frag.spv", "simple.comp.spv", "other.frag.spv", "other.comp.spv"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
    for (const auto& e : fs::directory_iterator(out))
        EXPECT_EQ(e.path().filename().string().rfind("bad.", 0), std::string::npos) << e.path();
}

TEST_F(Sl2glslTest, TwoSourcesOfOneShaderNameDoNotOverwriteEachOther) {
    const std::string first = write("simple.sl", kPlastic);
    const std::string second = write("again.sl", "surface simple() { Ci = color(1, 0, 0); }\n");
    const fs::path out = dir_ / "out";
    Result r = sl2glsl("-o '" + out.string() + "' '" + first + "' '" + second + "'");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find(second + ": its output"), std::string::npos) << r.output;
    std::ifstream in(out / "simple.frag.glsl");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("tint"), std::string::npos);  // the first source's shader
}

TEST_F(Sl2glslTest, StandardInputIsReadOnce) {
    Result r = sl2glsl("--check - -");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("standard input ('-') can be read once"), std::string::npos) << r.output;
}
