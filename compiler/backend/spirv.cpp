#include "compiler/spirv.h"

#include <cctype>
#include <limits>

#include <glslang/build_info.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/SPIRV/spirv.hpp>

#include <map>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

namespace shadetree::sl {

namespace {

// Vulkan 1.2 is the renderer's target; SPIR-V 1.5 is the newest it accepts.
constexpr spv_target_env kTargetEnv = SPV_ENV_VULKAN_1_2;

// glslang builds its built-in symbol tables once per process. The guard is
// constructed on first use (thread-safe since C++11) and finalises at exit.
void initializeGlslangOnce() {
    struct ProcessGuard {
        ProcessGuard() { glslang::InitializeProcess(); }
        ~ProcessGuard() { glslang::FinalizeProcess(); }
        ProcessGuard(const ProcessGuard&) = delete;
        ProcessGuard& operator=(const ProcessGuard&) = delete;
    };
    static const ProcessGuard guard;
}

EShLanguage toGlslang(ShaderStage stage) {
    switch (stage) {
    case ShaderStage::Vertex: return EShLangVertex;
    case ShaderStage::TessControl: return EShLangTessControl;
    case ShaderStage::TessEvaluation: return EShLangTessEvaluation;
    case ShaderStage::Geometry: return EShLangGeometry;
    case ShaderStage::Fragment: return EShLangFragment;
    case ShaderStage::Compute: return EShLangCompute;
    }
    return EShLangVertex;
}

bool startsWith(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

bool allDigits(std::string_view s) {
    if (s.empty()) return false;
    for (char c : s)
        if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    return true;
}

std::string_view trimRight(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

// Splits "name:line: text" into its parts. The name may itself contain ':'
// (a Windows path), so the location ends at the first ": " that follows
// ":digits".
bool splitLocation(std::string_view rest, GlslMessage& m) {
    for (size_t pos = rest.find(": "); pos != std::string_view::npos; pos = rest.find(": ", pos + 1)) {
        std::string_view loc = rest.substr(0, pos);
        size_t colon = loc.rfind(':');
        if (colon == std::string_view::npos || !allDigits(loc.substr(colon + 1))) continue;
        std::string_view lineText = loc.substr(colon + 1);
        if (lineText.size() > 9) return false;  // not a line number glslang would print
        m.file = std::string(loc.substr(0, colon));
        m.line = std::stoi(std::string(lineText));
        m.message = std::string(trimRight(rest.substr(pos + 2)));
        return true;
    }
    return false;
}

// The summary lines add nothing to the messages before them.
bool isSummary(std::string_view text) {
    if (text.find("compilation terminated") != std::string_view::npos) return true;
    size_t i = 0;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    return i > 0 && startsWith(text.substr(i), " compilation error");
}

void appendLog(std::string& log, std::string_view text) {
    if (text.empty()) return;
    log += text;
    if (log.back() != '\n') log += '\n';
}

spvtools::MessageConsumer collectInto(std::vector<GlslMessage>& messages, std::string& log) {
    return [&messages, &log](spv_message_level_t level, const char*, const spv_position_t&, const char* text) {
        GlslMessage m;
        switch (level) {
        case SPV_MSG_FATAL:
        case SPV_MSG_INTERNAL_ERROR:
        case SPV_MSG_ERROR: m.severity = GlslSeverity::Error; break;
        case SPV_MSG_WARNING: m.severity = GlslSeverity::Warning; break;
        default: m.severity = GlslSeverity::Note; break;
        }
        m.message = text ? text : "";
        appendLog(log, m.message);
        messages.push_back(std::move(m));
    };
}

// GlslangToSpv's logger writes "error: ...", "warning: ...", "TBD functionality: ...".
std::vector<GlslMessage> parseSpvBuildLog(std::string_view log) {
    std::vector<GlslMessage> out;
    while (!log.empty()) {
        size_t end = log.find('\n');
        std::string_view line = trimRight(log.substr(0, end));
        log.remove_prefix(end == std::string_view::npos ? log.size() : end + 1);
        if (line.empty()) continue;
        GlslMessage m;
        if (startsWith(line, "error: ")) {
            line.remove_prefix(7);
        } else {
            m.severity = GlslSeverity::Warning;
            if (startsWith(line, "warning: ")) line.remove_prefix(9);
        }
        m.message = std::string(line);
        out.push_back(std::move(m));
    }
    return out;
}

bool hasError(const std::vector<GlslMessage>& messages) {
    for (const GlslMessage& m : messages)
        if (m.severity == GlslSeverity::Error) return true;
    return false;
}

}  // namespace

const char* stageSuffix(ShaderStage stage) {
    switch (stage) {
    case ShaderStage::Vertex: return "vert";
    case ShaderStage::TessControl: return "tesc";
    case ShaderStage::TessEvaluation: return "tese";
    case ShaderStage::Geometry: return "geom";
    case ShaderStage::Fragment: return "frag";
    case ShaderStage::Compute: return "comp";
    }
    return "";
}

std::vector<GlslMessage> parseGlslangLog(std::string_view log) {
    struct Prefix {
        std::string_view text;
        GlslSeverity severity;
    };
    static constexpr Prefix kPrefixes[] = {
        {"ERROR: ", GlslSeverity::Error},          {"WARNING: ", GlslSeverity::Warning},
        {"INTERNAL ERROR: ", GlslSeverity::Error}, {"UNIMPLEMENTED: ", GlslSeverity::Error},
        {"NOTE: ", GlslSeverity::Note},            {"unknown error: ", GlslSeverity::Error},
    };
    std::vector<GlslMessage> out;
    bool lastKept = false;  // whether a continuation line belongs to a kept message
    while (!log.empty()) {
        size_t end = log.find('\n');
        std::string_view line = trimRight(log.substr(0, end));
        log.remove_prefix(end == std::string_view::npos ? log.size() : end + 1);
        if (line.empty()) continue;

        const Prefix* prefix = nullptr;
        for (const Prefix& p : kPrefixes)
            if (startsWith(line, p.text)) {
                prefix = &p;
                break;
            }
        if (!prefix) {
            // Some link errors continue on the next lines (the list of entry points).
            if (lastKept) out.back().message += "\n" + std::string(line);
            continue;
        }
        std::string_view rest = line.substr(prefix->text.size());
        GlslMessage m;
        m.severity = prefix->severity;
        if (!splitLocation(rest, m)) m.message = std::string(rest);
        lastKept = !isSummary(m.message);
        if (lastKept) out.push_back(std::move(m));
    }
    return out;
}

bool validateSpirv(std::span<const uint32_t> words, std::vector<GlslMessage>* messages, std::string* log) {
    std::vector<GlslMessage> found;
    std::string text;
    spvtools::SpirvTools tools(kTargetEnv);
    tools.SetMessageConsumer(collectInto(found, text));
    bool ok = !words.empty() && tools.Validate(words.data(), words.size(), spvtools::ValidatorOptions());
    if (!ok && words.empty()) {
        found.push_back({GlslSeverity::Error, "", 0, "empty SPIR-V module"});
        appendLog(text, found.back().message);
    }
    if (!ok && !hasError(found)) {
        found.push_back({GlslSeverity::Error, "", 0, "SPIR-V validation failed"});
        appendLog(text, found.back().message);
    }
    if (messages) messages->insert(messages->end(), found.begin(), found.end());
    if (log) *log += text;
    return ok;
}

SpirvResult optimizeSpirv(std::span<const uint32_t> words) {
    SpirvResult result;
    if (!validateSpirv(words, &result.messages, &result.log)) return result;
    spvtools::Optimizer optimizer(kTargetEnv);
    optimizer.SetMessageConsumer(collectInto(result.messages, result.log));
    optimizer.RegisterPerformancePasses();
    spvtools::OptimizerOptions options;
    options.set_run_validator(false);  // validated just above
    std::vector<uint32_t> optimized;
    if (!optimizer.Run(words.data(), words.size(), &optimized, options)) {
        result.messages.push_back({GlslSeverity::Error, "", 0, "SPIR-V optimisation failed"});
        appendLog(result.log, result.messages.back().message);
        return result;
    }
    // An optimiser bug must not reach a driver, which may crash on bad SPIR-V.
    if (!validateSpirv(optimized, &result.messages, &result.log)) return result;
    result.words = std::move(optimized);
    result.ok = true;
    return result;
}

SpirvResult compileGlslToSpirv(std::string_view glsl, ShaderStage stage, const SpirvOptions& options) {
    initializeGlslangOnce();
    SpirvResult result;
    const EShLanguage language = toGlslang(stage);
    const auto messageFlags = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);

    if (glsl.size() > static_cast<size_t>(std::numeric_limits<int>::max())) {
        result.messages.push_back({GlslSeverity::Error, "", 0, "GLSL source too large"});
        result.log = result.messages.back().message + "\n";
        return result;
    }

    glslang::TShader shader(language);
    const char* text = glsl.data();
    const int length = static_cast<int>(glsl.size());
    shader.setStringsWithLengths(&text, &length, 1);
    shader.setEntryPoint(options.entryPoint.c_str());
    shader.setSourceEntryPoint(options.entryPoint.c_str());
    shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_2);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_5);

    const bool parsed = shader.parse(GetDefaultResources(), 450, ECoreProfile, false, false, messageFlags);
    appendLog(result.log, shader.getInfoLog());
    appendLog(result.log, shader.getInfoDebugLog());
    if (!parsed) {
        result.messages = parseGlslangLog(result.log);
        if (!hasError(result.messages)) result.messages.push_back({GlslSeverity::Error, "", 0, "GLSL compilation failed"});
        return result;
    }

    glslang::TProgram program;
    program.addShader(&shader);
    const bool linked = program.link(messageFlags);
    appendLog(result.log, program.getInfoLog());
    appendLog(result.log, program.getInfoDebugLog());
    result.messages = parseGlslangLog(result.log);
    const glslang::TIntermediate* intermediate = program.getIntermediate(language);
    if (!linked || !intermediate) {
        if (!hasError(result.messages)) result.messages.push_back({GlslSeverity::Error, "", 0, "GLSL link failed"});
        return result;
    }

    glslang::SpvOptions spvOptions;
    spvOptions.generateDebugInfo = options.debugInfo;
    spvOptions.disableOptimizer = true;  // SPIRV-Tools runs below, when asked
    spvOptions.validate = false;
    spv::SpvBuildLogger logger;
    std::vector<uint32_t> words;
    glslang::GlslangToSpv(*intermediate, words, &logger, &spvOptions);
    const std::string spvLog = logger.getAllMessages();
    appendLog(result.log, spvLog);
    const std::vector<GlslMessage> spvMessages = parseSpvBuildLog(spvLog);
    result.messages.insert(result.messages.end(), spvMessages.begin(), spvMessages.end());
    if (hasError(spvMessages)) return result;

    if (!validateSpirv(words, &result.messages, &result.log)) return result;
    if (options.optimize) {
        SpirvResult optimized = optimizeSpirv(words);
        result.log += optimized.log;
        for (GlslMessage& m : optimized.messages) result.messages.push_back(std::move(m));
        if (!optimized.ok) return result;
        words = std::move(optimized.words);
    }
    result.words = std::move(words);
    result.ok = true;
    return result;
}

UniformBlockUse uniformBlockUse(std::span<const uint32_t> words, uint32_t set, uint32_t binding) {
    UniformBlockUse use;
    if (words.size() < 5 || words[0] != spv::MagicNumber) {
        use.all = true;
        return use;
    }
    // Pass 1: decorations, pointer types, variables and constants.
    std::map<uint32_t, uint32_t> setOf, bindingOf, pointee, variableType, constants;
    std::map<uint32_t, std::map<uint32_t, uint32_t>> memberOffset;  // struct -> member -> Offset
    for (size_t at = 5; at < words.size();) {
        const uint32_t count = words[at] >> 16, op = words[at] & 0xffff;
        if (count == 0 || at + count > words.size()) {
            use.all = true;
            return use;
        }
        const uint32_t* w = &words[at];
        if (op == spv::OpDecorate && count >= 4 && w[2] == spv::DecorationDescriptorSet) setOf[w[1]] = w[3];
        if (op == spv::OpDecorate && count >= 4 && w[2] == spv::DecorationBinding) bindingOf[w[1]] = w[3];
        if (op == spv::OpMemberDecorate && count >= 5 && w[3] == spv::DecorationOffset) memberOffset[w[1]][w[2]] = w[4];
        if (op == spv::OpTypePointer && count >= 4) pointee[w[1]] = w[3];
        if (op == spv::OpVariable && count >= 4 && w[3] == spv::StorageClassUniform) variableType[w[2]] = w[1];
        if (op == spv::OpConstant && count >= 4) constants[w[2]] = w[3];
        at += count;
    }
    uint32_t block = 0, blockType = 0;
    for (const auto& [var, type] : variableType)
        if (setOf.count(var) && setOf[var] == set && bindingOf.count(var) && bindingOf[var] == binding) {
            block = var;
            blockType = pointee[type];
        }
    if (!block) return use;
    for (const auto& [member, offset] : memberOffset[blockType]) use.memberOffsets.push_back(offset);
    use.memberRead.assign(use.memberOffsets.size(), false);
    // Pass 2: every use of the block's variable.
    for (size_t at = 5; at < words.size();) {
        const uint32_t count = words[at] >> 16, op = words[at] & 0xffff;
        const uint32_t* w = &words[at];
        at += count;
        if (op == spv::OpDecorate || op == spv::OpName || op == spv::OpEntryPoint || op == spv::OpVariable) continue;
        const bool chain = (op == spv::OpAccessChain || op == spv::OpInBoundsAccessChain) && count >= 5 && w[3] == block;
        if (chain && constants.count(w[4]) && constants[w[4]] < use.memberRead.size()) {
            use.memberRead[constants[w[4]]] = true;
            continue;
        }
        for (uint32_t k = 1; k < count; ++k)
            if (w[k] == block) use.all = true;  // a use not followed (or a literal equal to its id: the same)
    }
    if (use.all) use.memberRead.assign(use.memberOffsets.size(), true);
    return use;
}

std::string spirvToolVersions() {
    return "glslang " + std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
           std::to_string(GLSLANG_VERSION_PATCH) + GLSLANG_VERSION_FLAVOR + ", SPIRV-Tools " +
           spvSoftwareVersionDetailsString();
}

}  // namespace shadetree::sl
