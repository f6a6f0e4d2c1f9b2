#include "glsl_compiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>

namespace vkphong::gpu {
namespace fs = std::filesystem;
namespace {

std::optional<std::string> readText(const fs::path& file) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return std::nullopt;
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Resolves "name" against the including file's folder, then the include dirs, and
// records each file it opens so hot reload can watch them.
class Includer : public glslang::TShader::Includer {
public:
    Includer(const std::vector<fs::path>& dirs, std::vector<fs::path>& opened) : dirs_(dirs), opened_(opened) {}

    IncludeResult* includeLocal(const char* name, const char* includer, size_t) override {
        return open(fs::path(includer).parent_path() / name);
    }
    IncludeResult* includeSystem(const char* name, const char*, size_t) override {
        for (const fs::path& dir : dirs_)
            if (IncludeResult* result = open(dir / name)) return result;
        return nullptr;
    }
    void releaseInclude(IncludeResult* result) override {
        if (!result) return;  // glslang also releases failed lookups
        delete static_cast<std::string*>(result->userData);
        delete result;
    }

private:
    IncludeResult* open(const fs::path& path) {
        std::optional<std::string> text = readText(path);
        if (!text) return nullptr;
        opened_.push_back(path.lexically_normal());
        auto* owned = new std::string(std::move(*text));
        return new IncludeResult(path.lexically_normal().string(), owned->data(), owned->size(), owned);
    }

    const std::vector<fs::path>& dirs_;
    std::vector<fs::path>& opened_;
};

// Whether `message` starts with "file:LINE:".
bool startsWithPlace(const std::string& message, const std::string& file) {
    if (message.compare(0, file.size() + 1, file + ":") != 0) return false;
    std::size_t i = file.size() + 1;
    while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i]))) ++i;
    return i > file.size() + 1 && i < message.size() && message[i] == ':';
}

// glslang logs "ERROR: file:line: message"; keep those as "file:line: message", give
// the ones without a place ("ERROR: Linking fragment stage: ...") the shader's name, and
// drop the summary ("ERROR: 1 compilation errors.  No code generated.") and the
// "compilation terminated" glslang adds after the error that stopped it, so the first
// line is the real error. `files`: the shader and the files it included.
void collectErrors(const char* log, const std::string& name, const std::vector<fs::path>& files,
                   std::vector<std::string>& errors) {
    auto located = [&](const std::string& message) {
        return startsWithPlace(message, name) || std::any_of(files.begin(), files.end(), [&](const fs::path& file) {
                   return startsWithPlace(message, file.string());
               });
    };
    std::vector<std::string> found;
    std::istringstream lines(log);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("ERROR: ", 0) != 0) continue;
        std::string message = line.substr(7);
        message.erase(message.find_last_not_of(" \t\r") + 1);
        if (message.find("compilation errors") != std::string::npos ||
            message.find("No code generated") != std::string::npos)
            continue;
        found.push_back(located(message) ? message : name + ": " + message);
    }
    const auto terminated = [](const std::string& e) { return e.ends_with("'' : compilation terminated"); };
    if (std::any_of(found.begin(), found.end(), [&](const std::string& e) { return !terminated(e); }))
        std::erase_if(found, terminated);
    errors.insert(errors.end(), found.begin(), found.end());
}

void initializeGlslangOnce() {
    static std::once_flag once;
    std::call_once(once, [] {
        glslang::InitializeProcess();
        std::atexit([] { glslang::FinalizeProcess(); });
    });
}

}  // namespace

fs::path builtinShaderDir() {
    if (const char* dir = std::getenv("VKPHONG_SHADER_DIR"); dir && *dir) return dir;
    return VKPHONG_SOURCE_SHADER_DIR;
}

ShaderStage stageOf(const fs::path& file) {
    if (file.extension() == ".vert") return ShaderStage::Vertex;
    if (file.extension() == ".frag") return ShaderStage::Fragment;
    throw ShaderError(file.string() + ": unknown shader stage (use a .vert or .frag file)");
}

CompileResult compileGlsl(std::string_view source, const fs::path& name, ShaderStage stage,
                          const std::vector<fs::path>& includeDirs) {
    initializeGlslangOnce();
    const EShLanguage language = stage == ShaderStage::Vertex ? EShLangVertex : EShLangFragment;
    CompileResult result;
    result.dependencies.push_back(name.lexically_normal());

    glslang::TShader shader(language);
    const std::string text(source), nameText = name.string();
    const char* strings[] = {text.c_str()};
    const int lengths[] = {static_cast<int>(text.size())};
    const char* names[] = {nameText.c_str()};
    shader.setStringsWithLengthsAndNames(strings, lengths, names, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);

    const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
    Includer includer(includeDirs, result.dependencies);
    if (!shader.parse(GetDefaultResources(), 100, false, messages, includer)) {
        collectErrors(shader.getInfoLog(), nameText, result.dependencies, result.errors);
        if (result.errors.empty()) result.errors.push_back(nameText + ": " + shader.getInfoLog());
        return result;
    }
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) {
        collectErrors(program.getInfoLog(), nameText, result.dependencies, result.errors);
        if (result.errors.empty()) result.errors.push_back(nameText + ": link failed: " + program.getInfoLog());
        return result;
    }
    glslang::SpvOptions options;
    glslang::GlslangToSpv(*program.getIntermediate(language), result.spirv, &options);
    if (std::optional<ShaderInterface> reflected = reflectInterface(program)) {
        result.shaderInterface = std::move(*reflected);
    } else {
        result.errors.push_back(nameText + ": glslang could not reflect the shader's interface");
        result.spirv.clear();
    }
    return result;
}

CompileResult compileGlslFile(const fs::path& file) {
    const ShaderStage stage = stageOf(file);
    std::optional<std::string> text = readText(file);
    if (!text) {
        CompileResult result;
        result.errors.push_back(file.string() + ": cannot read file");
        return result;
    }
    CompileResult result = compileGlsl(*text, file, stage, {builtinShaderDir()});
    if (result.ok()) {
        result.errors = checkInterface(file, stage, result.shaderInterface);
        if (!result.ok()) result.spirv.clear();
    }
    return result;
}

std::vector<uint32_t> compileGlslFileOrThrow(const fs::path& file) {
    CompileResult result = compileGlslFile(file);
    if (result.ok()) return std::move(result.spirv);
    std::string message;
    for (const std::string& error : result.errors) message += (message.empty() ? "" : "\n") + error;
    throw ShaderError(message);
}

}  // namespace vkphong::gpu
