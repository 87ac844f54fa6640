// Pieces of stage assembly: the default harness (backend/stages.cpp) builds its
// stages from them, and so does the renderer (runtime/render/render_stages.cpp).
// Public: the renderer reads the shading language's globals through it, not
// through the front end's table.
#pragma once

#include <string>
#include <vector>

#include "compiler/emit_glsl.h"

namespace shadetree::sl::stages {

int components(BaseType t);
// The floats a global of the shading language holds (3 for a point or colour, 1 for a float),
// or 0 for a name that is no global.
int globalComponents(const std::string& name);
bool hasPrelude(const EmittedShader& m, BuiltinFamily f);
bool isUniformGlobal(const std::string& g);
// #version, extensions, the ABI prologue and the hook declarations.
std::string header(bool derivatives);
// The prelude items the modules call (each once), the message-hook
// declarations, then the modules' code.
std::string preludeAndModules(const std::vector<const EmittedShader*>& modules);
std::string messageHookSignature(const MessageHook& h);
// Its definition where nothing answers it: 0 (shadername: the empty string).
std::string messageHookDefault(const MessageHook& h);
std::vector<MessageHook> messageHooks(const std::vector<const EmittedShader*>& modules);
// The std140 block of a module's uniform parameters at set 1, binding 0.
// With `nested`, that module's uniform parameters follow as a struct member
// `<its prefix>part`, at offset max(16, m.uniformBlockSize) (a displacement's, after the surface's).
std::string uniformBlock(const EmittedShader& m, const EmittedShader* nested = nullptr);
// A value of `comps` floats read from / written to float array `buf` at base + offset
// (ReadBy::Call: `buf` is a function of the index, `buf(base + offset)`).
enum class ReadBy { Index, Call };
std::string readFloats(const std::string& buf, const std::string& base, int offset, int comps, BaseType t,
                       ReadBy by = ReadBy::Index);
std::string writeFloats(const std::string& buf, const std::string& base, int offset, int comps,
                        const std::string& value);

}  // namespace shadetree::sl::stages
