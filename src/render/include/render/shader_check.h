// `vkphong shader check`'s work: compile each shader and check its interface against
// the host, a .frag also against the vertex shader it would run with.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vkphong::render {

// Every error, "file:line: message", in the order of the files (a .frag's interface
// errors after its own); none when all are good. A .frag is paired with the .vert of
// the same name among `files` (foo.vert with foo.frag), else with the built-in
// phong.vert, which is what `capture --frag` alone pairs it with.
std::vector<std::string> checkShaderFiles(const std::vector<std::filesystem::path>& files);

}  // namespace vkphong::render
