// GLSL 4.50 (Vulkan semantics) to SPIR-V, in-process: glslang compiles,
// SPIRV-Tools validates for Vulkan 1.2 and, on request, optimises.
//
// glslang's messages come back parsed, with the line glslang reports. The
// back end emits `#line N "file.sl"` directives, so a GLSL error maps back to
// the .sl line that produced it; glslang accepts a file name there only
// with `#extension GL_GOOGLE_cpp_style_line_directive : require`.
// glslang stops at its first error (its error recovery is not trusted), so
// a failed compile reports one error.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shadetree::sl {

enum class ShaderStage { Vertex, TessControl, TessEvaluation, Geometry, Fragment, Compute };

// "vert", "tesc", "tese", "geom", "frag", "comp": the usual file suffixes.
const char* stageSuffix(ShaderStage stage);

enum class GlslSeverity { Note, Warning, Error };

struct GlslMessage {
    GlslSeverity severity = GlslSeverity::Error;
    // The source name glslang gives: the file of the last `#line N "file"`,
    // the string number of `#line N S` ("0" by default), or empty when the
    // message has no location (link errors, SPIR-V validation).
    std::string file;
    int line = 0;  // 0 when the message has no location
    std::string message;
};

struct SpirvOptions {
    std::string entryPoint = "main";
    bool optimize = false;   // spvtools::Optimizer's performance passes, then validate again
    bool debugInfo = false;  // OpLine/OpSource, for debuggers and capture tools
};

struct SpirvResult {
    bool ok = false;
    std::vector<uint32_t> words;        // empty unless ok
    std::string log;                    // everything glslang and SPIRV-Tools said, as they said it
    std::vector<GlslMessage> messages;  // errors and warnings, in order
};

// Compiles one stage. Thread-safe: glslang's process set-up happens once.
SpirvResult compileGlslToSpirv(std::string_view glsl, ShaderStage stage, const SpirvOptions& options = {});

// SPIRV-Tools' validator with the Vulkan 1.2 rules; fills `messages` and `log`
// on failure. Safe on any words, including garbage.
bool validateSpirv(std::span<const uint32_t> words, std::vector<GlslMessage>* messages = nullptr,
                   std::string* log = nullptr);

// The performance passes; the result is validated. `ok` is false when the
// input is invalid or the optimiser fails.
SpirvResult optimizeSpirv(std::span<const uint32_t> words);

// The versions of glslang and SPIRV-Tools this build uses ("glslang 12.0.0, SPIRV-Tools v2022.4 ..."):
// part of what a cached module was made by.
std::string spirvToolVersions();

// What a module may read of the uniform block at (set, binding): the std140 offsets of the
// block's members in order, and for each whether the module reads it (through an access chain
// with that member's constant index). `all` where the module uses the block in a way that is
// not followed (loads it whole, passes a pointer to it); nothing read where the module has no
// such block. A nested struct member counts whole.
struct UniformBlockUse {
    std::vector<uint32_t> memberOffsets;
    std::vector<bool> memberRead;
    bool all = false;
};
UniformBlockUse uniformBlockUse(std::span<const uint32_t> words, uint32_t set, uint32_t binding);

// Parses glslang's info log ("ERROR: file:line: message" lines).
std::vector<GlslMessage> parseGlslangLog(std::string_view log);

}  // namespace shadetree::sl
