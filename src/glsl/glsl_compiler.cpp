#include "glsl/glsl_compiler.h"

#include "io/input_file.h"
#include "user_inputs_reflect.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

namespace vkphong::glsl {
namespace fs = std::filesystem;
namespace {

// How deep #include may nest: the root's own includes are at depth 1. Guarded includes
// never come near it; an unguarded cycle reaches it after a few dozen copies.
constexpr std::size_t kMaxIncludeDepth = 32;
// How many files one compile may include in all: files that each include the next one
// twice expand 2^depth times without any cycle; real shaders include a handful.
constexpr std::size_t kMaxIncludes = 4096;

bool sameFile(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    return fs::equivalent(a, b, ec) || a.lexically_normal() == b.lexically_normal();
}

// Resolves "name" against the including file's folder, then the include dirs, and
// records each file it opens or looks for, so hot reload can watch them.
//
// Recursion: a file may appear on the include chain twice, because a guarded one
// (#ifndef X / #define X) includes nothing the second time, and only the preprocessor
// knows that. So the includer keeps the chain of open files and refuses nothing until
// an include would go deeper than kMaxIncludeDepth. Then, if the file is already on the
// chain, it reports the cycle from its last appearance ("include recursion: a -> b ->
// a", or "a includes itself"), else the depth. The shader itself is never included. Either error stops all further includes of this compile: they
// would only repeat it, and a file that includes itself twice would repeat it 2^32 times.
//
// Errors reach glslang as an IncludeResult with no header name and the message as its
// data; glslang logs it as "file:line: '#include' : MESSAGE for header name: NAME" at
// the #include, and tidyIncludeErrors() makes that "file:line: MESSAGE".
class Includer : public glslang::TShader::Includer {
public:
    Includer(const std::string& root, const std::vector<fs::path>& dirs, std::vector<fs::path>& watched)
        : dirs_(dirs), watched_(watched), chain_{root} {}
    ~Includer() override { releaseInclude(std::exchange(pending_, nullptr)); }
    Includer(const Includer&) = delete;
    Includer& operator=(const Includer&) = delete;

    IncludeResult* includeLocal(const char* name, const char* includer, std::size_t depth) override {
        releaseInclude(std::exchange(pending_, nullptr));
        tried_.clear();
        IncludeResult* result = include(name, includer, depth, {fs::path(includer).parent_path() / name});
        // glslang tries includeSystem next after anything but a success: hand a refusal on.
        if (result && result->headerName.empty()) pending_ = std::exchange(result, nullptr);
        return result;
    }
    IncludeResult* includeSystem(const char* name, const char* includer, std::size_t depth) override {
        if (pending_) return std::exchange(pending_, nullptr);
        std::vector<fs::path> candidates;
        for (const fs::path& dir : dirs_) candidates.push_back(dir / name);
        IncludeResult* result = include(name, includer, depth, candidates);
        if (!result) watchAll(tried_);  // found nowhere: creating it in any of those places fixes it
        tried_.clear();
        return result;
    }
    void releaseInclude(IncludeResult* result) override {
        if (!result) return;  // glslang also releases failed lookups
        delete static_cast<std::string*>(result->userData);
        delete result;
    }
    // The refusals it gave glslang, to find in its log.
    const std::vector<std::string>& refusals() const { return refusals_; }
    // The recursion or depth error, once one happened; then the compile's only error.
    const std::string& fatal() const { return fatal_; }

private:
    // nullptr: not found there; a result without a header name: refused.
    IncludeResult* include(const char* name, const char* includer, std::size_t depth,
                           const std::vector<fs::path>& candidates) {
        if (!fatal_.empty()) return skip(name);
        trimChain(includer, depth);
        for (const fs::path& candidate : candidates) {
            const fs::path path = candidate.lexically_normal();
            std::error_code ec;
            if (fs::status(path, ec).type() == fs::file_type::not_found) {
                tried_.push_back(path);
                continue;
            }
            watchAll({path});  // even if refused: replacing it must trigger a reload
            // The shader itself must start with #version (Vulkan GLSL needs one), which no
            // #ifndef guard may precede: including it always repeats it whole.
            if (depth > kMaxIncludeDepth || sameFile(chain_.front(), path)) return stop(path);
            if (++included_ > kMaxIncludes) return tooMany();
            try {
                auto* text = new std::string(io::readInputFile(path));
                chain_.push_back(path.string());
                return new IncludeResult(path.string(), text->data(), text->size(), text);
            } catch (const io::InputFileError& e) {
                return refuse(e.what());
            }
        }
        return nullptr;
    }

    // glslang asks with the depth the new file would have, so the includer is
    // chain_[depth - 1]: forget the files whose text has ended since the last include.
    void trimChain(const char* includer, std::size_t depth) {
        if (chain_.size() > depth) chain_.resize(depth);
        while (chain_.size() < depth) chain_.push_back(includer);  // not expected: keep it whole
    }

    IncludeResult* stop(const fs::path& path) {
        fatal_ = "includes nested deeper than " + std::to_string(kMaxIncludeDepth);
        for (std::size_t i = chain_.size(); i-- > 0;) {
            if (!sameFile(chain_[i], path)) continue;
            fatal_ = "include recursion: ";
            if (i + 1 == chain_.size()) {
                fatal_ += chain_[i] + " includes itself";
                break;
            }
            for (std::size_t j = i; j < chain_.size(); ++j) fatal_ += chain_[j] + " -> ";
            fatal_ += chain_[i];
            break;
        }
        return refuse(fatal_);
    }

    IncludeResult* tooMany() {
        fatal_ = "more than " + std::to_string(kMaxIncludes) + " includes in one compile";
        return refuse(fatal_);
    }

    IncludeResult* refuse(const std::string& message) {
        refusals_.push_back(message);
        auto* text = new std::string(message);
        return new IncludeResult("", text->data(), text->size(), text);
    }

    // A found, empty include: glslang goes on without an error of its own.
    static IncludeResult* skip(const char* name) { return new IncludeResult(name, nullptr, 0, nullptr); }

    void watchAll(const std::vector<fs::path>& paths) {
        for (const fs::path& path : paths)
            if (std::find(watched_.begin(), watched_.end(), path) == watched_.end()) watched_.push_back(path);
    }

    const std::vector<fs::path>& dirs_;
    std::vector<fs::path>& watched_;
    std::vector<std::string> chain_;  // the names glslang gives the open files, the root first
    std::vector<fs::path> tried_;     // where the current include was not found
    std::vector<std::string> refusals_;
    std::string fatal_;
    std::size_t included_ = 0;
    IncludeResult* pending_ = nullptr;  // includeLocal's refusal, for the includeSystem call after it
};

// glslang's "file:line: '#include' : MESSAGE for header name: NAME" for a refusal of
// the Includer, as "file:line: MESSAGE". After a recursion or depth error, that error
// is the only one: the rest are the expanded copies' redefinitions and the like.
void tidyIncludeErrors(const Includer& includer, std::vector<std::string>& errors) {
    for (std::string& error : errors)
        for (const std::string& refusal : includer.refusals()) {
            const std::size_t at = error.find(": '#include' : " + refusal + " for header name: ");
            if (at != std::string::npos) error = error.substr(0, at) + ": " + refusal;
        }
    if (includer.fatal().empty()) return;
    const auto found = std::find_if(errors.begin(), errors.end(),
                                    [&](const std::string& e) { return e.ends_with(": " + includer.fatal()); });
    if (found != errors.end()) errors = {*found};
}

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

// Compiles, reflects and checks against `host`.
CompileResult compileGlsl(std::string_view source, const fs::path& name, ShaderStage stage,
                          const std::vector<fs::path>& includeDirs, const ShaderInterface& host) {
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
    // glslangValidator's --target-env values (cmake/Shaders.cmake).
    shader.setEnvClient(glslang::EShClientVulkan, glslang::VKPHONG_GLSL_CLIENT);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::VKPHONG_GLSL_TARGET);

    // What glslangValidator's --target-env vulkan turns on.
    const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
    Includer includer(nameText, includeDirs, result.dependencies);
    if (!shader.parse(GetDefaultResources(), 100, false, messages, includer)) {
        collectErrors(shader.getInfoLog(), nameText, result.dependencies, result.errors);
        tidyIncludeErrors(includer, result.errors);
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
    std::optional<ShaderInterface> reflected = reflectInterface(program, result.spirv);
    if (!reflected) {
        result.errors.push_back(nameText + ": glslang could not reflect the shader's interface");
        result.spirv.clear();
        return result;
    }
    result.shaderInterface = std::move(*reflected);
    result.errors = checkInterface(name, stage, result.shaderInterface, host);
    const std::vector<std::string> userErrors = reflectUserInputs(*program.getIntermediate(language), result.spirv,
                                                                  result.shaderInterface, host, result.dependencies,
                                                                  result.userInputs);
    result.errors.insert(result.errors.end(), userErrors.begin(), userErrors.end());
    if (!result.ok()) result.spirv.clear();
    return result;
}

}  // namespace

std::string errorLines(const std::vector<std::string>& errors) {
    std::string text;
    for (const std::string& line : errors) text += (text.empty() ? "" : "\n") + line;
    return text;
}

fs::path builtinShaderDir() {
    if (const char* dir = std::getenv("VKPHONG_SHADER_DIR"); dir && *dir) return dir;
    return VKPHONG_GLSL_INCLUDE_DIR;  // glslangValidator's -I (cmake/Shaders.cmake)
}

ShaderStage stageOf(const fs::path& file) {
    if (file.extension() == ".vert") return ShaderStage::Vertex;
    if (file.extension() == ".frag") return ShaderStage::Fragment;
    throw ShaderError(file.string() + ": unknown shader stage (use a .vert or .frag file)");
}

CompileResult compileGlslFile(const fs::path& file, const ShaderInterface& host) {
    io::inputSizeLimit();  // a malformed VKPHONG_MAX_INPUT_BYTES is the run's error, not this file's
    std::string text;
    try {
        io::checkInputFile(file);  // before the stage: /dev/zero is "not a regular file"
        stageOf(file);
        text = io::readInputFile(file);
    } catch (const io::InputFileError& e) {
        CompileResult result;
        result.dependencies.push_back(file.lexically_normal());  // watched: it may become a good file
        result.errors.push_back(e.what());
        return result;
    }
    const ShaderStage stage = stageOf(file);
    return compileGlsl(text, file, stage, {builtinShaderDir()}, host);
}

}  // namespace vkphong::glsl
