// Independent CPU work spread over every core: a shader's stages to SPIR-V
// (backend.cpp), a frame's tessellation and pipelines (runtime/render).
#pragma once

#include <cstddef>
#include <functional>

namespace shadetree {

// Calls work(0) .. work(count - 1), each once, on up to as many threads as
// the machine has cores (this one among them); returns when all are done.
// `work` must be safe to run concurrently for different indices.
void forEachOnEveryCore(size_t count, const std::function<void(size_t)>& work);

}  // namespace shadetree
