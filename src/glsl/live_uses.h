// What the code reachable from main() reads, found by walking glslang's AST the way its
// reflection does (TLiveTraverser: called functions only, constant-false branches
// skipped). Reflection lists live block members but not which components of a vector
// are read, nor where a sampler is declared or used; this walk answers both.
#pragma once

#include <glslang/MachineIndependent/localintermediate.h>

#include <map>
#include <set>
#include <string>

namespace vkphong::glsl {

struct LiveUses {
    // A block's instance name ("params"; glslang's "anon@N" for an anonymous one) ->
    // the indices of the members main() reads.
    std::map<std::string, std::set<int>> blockMembers;
    std::set<int> countsComponents;          // components of frame.counts read: 0 x .. 3 w
    std::map<std::string, std::string> firstUse;  // a global's name -> "file:line" of its first read
};

LiveUses findLiveUses(const glslang::TIntermediate& intermediate);

}  // namespace vkphong::glsl
