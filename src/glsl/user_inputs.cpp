#include "glsl/user_inputs.h"

#include "glslang_types.h"
#include "io/input_file.h"
#include "live_uses.h"
#include "member_comment.h"
#include "user_inputs_reflect.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

namespace vkphong::glsl {
namespace {

using glslang::TType;

// shared.h's SET_USER and BINDING_PARAMS (the contract: ../shared/CLI.md, "Shader
// playground"); the glsl room knows the host only as data, and these two as names.
constexpr uint32_t kUserSet = 2, kParamsBinding = 0;
constexpr const char* kAllowedTypes = "float, int, vec2, vec3 or vec4";

std::optional<UserType> userType(const TType& type) {
    if (type.isArray() || type.isStruct() || type.isMatrix()) return std::nullopt;
    if (type.getBasicType() == glslang::EbtInt && type.isScalar()) return UserType::Int;
    if (type.getBasicType() != glslang::EbtFloat) return std::nullopt;
    constexpr UserType bySize[] = {UserType::Float, UserType::Float, UserType::Vec2, UserType::Vec3, UserType::Vec4};
    return bySize[type.getVectorSize()];
}

bool isSampler2D(const TType& type) {
    const glslang::TSampler& s = type.getSampler();
    return type.getBasicType() == glslang::EbtSampler && !type.isArray() && s.isCombined() && !s.isImage() &&
           s.dim == glslang::Esd2D && !s.isArrayed() && !s.isShadow() && !s.isMultiSample() &&
           s.type == glslang::EbtFloat;
}

std::string place(const glslang::TSourceLoc& loc) {
    return loc.name && loc.line > 0 ? std::string(loc.name->c_str()) + ":" + std::to_string(loc.line) : std::string();
}

// The source lines of the files glslang names, each read once.
class SourceLines {
public:
    std::string line(const glslang::TSourceLoc& loc) {
        if (!loc.name || loc.line <= 0) return {};
        const std::vector<std::string>& lines = read(loc.name->c_str());
        const auto index = static_cast<std::size_t>(loc.line - 1);
        return index < lines.size() ? lines[index] : std::string();
    }

    // "file:line" of the first line in `files` declaring a sampler `name` (glslang keeps
    // no declaration line for a variable outside a block); empty: none found.
    std::string declaration(const std::vector<std::filesystem::path>& files, const std::string& name) {
        const std::regex declared("\\bsampler\\w*\\s+" + name + "\\s*[;\\[]");
        for (const std::filesystem::path& file : files) {
            const std::vector<std::string>& lines = read(file.string());
            for (std::size_t i = 0; i < lines.size(); ++i)
                if (std::regex_search(lines[i].substr(0, lines[i].find("//")), declared))
                    return file.string() + ":" + std::to_string(i + 1);
        }
        return {};
    }

private:
    const std::vector<std::string>& read(const std::string& file) {
        auto [found, added] = files_.try_emplace(file);
        if (added) try {
                std::istringstream text(io::readInputFile(file));
                for (std::string l; std::getline(text, l);) found->second.push_back(l);
            } catch (const io::InputFileError&) {  // gone since the compile (or never there): no lines
            }
        return found->second;
    }

    std::map<std::string, std::vector<std::string>> files_;
};

// The program's global declarations: uniforms and buffers included, used or not.
std::vector<const glslang::TIntermSymbol*> linkerObjects(const glslang::TIntermediate& intermediate) {
    std::vector<const glslang::TIntermSymbol*> symbols;
    for (const TIntermNode* node : intermediate.getTreeRoot()->getAsAggregate()->getSequence()) {
        const glslang::TIntermAggregate* objects = node->getAsAggregate();
        if (!objects || objects->getOp() != glslang::EOpLinkerObjects) continue;
        for (const TIntermNode* object : objects->getSequence())
            if (const glslang::TIntermSymbol* symbol = object->getAsSymbolNode()) symbols.push_back(symbol);
    }
    return symbols;
}

struct Slot {
    uint32_t set = 0, binding = 0;
};

Slot slotOf(const glslang::TQualifier& q) {
    return {q.hasSet() ? q.layoutSet : 0u, q.hasBinding() ? q.layoutBinding : 0u};
}

class Reflector {
public:
    Reflector(const glslang::TIntermediate& intermediate, const ShaderInterface& shader, const ShaderInterface& host,
              const std::vector<std::filesystem::path>& sources, UserInputs& into)
        : uses_(findLiveUses(intermediate)), shader_(shader), host_(host), sources_(sources), into_(into) {}

    void declaration(const glslang::TIntermSymbol& symbol) {
        const TType& type = symbol.getType();
        const Slot slot = slotOf(type.getQualifier());
        const bool block = type.getBasicType() == glslang::EbtBlock;
        const glslang::TQualifier& q = type.getQualifier();
        if (!q.isUniformOrBuffer() || q.isPushConstant()) return;
        if (slot.set != kUserSet && !(block && type.getTypeName() == "Params")) return;
        const bool atParams = slot.set == kUserSet && slot.binding == kParamsBinding;
        if (block && atParams && q.storage == glslang::EvqUniform)
            params(symbol);
        else if (!block && slot.binding != kParamsBinding && isSampler2D(type))
            sampler(symbol, slot);
        else if (!reportedByInterfaceCheck(slot))
            refuse(symbol, slot);
    }

    std::vector<std::string> take() { return std::move(errors_); }
    const LiveUses& uses() const { return uses_; }

private:
    const Descriptor* used(Slot slot) const {
        const auto d = std::find_if(shader_.descriptors.begin(), shader_.descriptors.end(),
                                    [&](const Descriptor& c) { return c.set == slot.set && c.binding == slot.binding; });
        return d == shader_.descriptors.end() ? nullptr : &*d;
    }

    // checkInterface names a used declaration the host binds something else at.
    bool reportedByInterfaceCheck(Slot slot) const {
        const Descriptor* d = used(slot);
        return d && std::none_of(host_.descriptors.begin(), host_.descriptors.end(), [&](const Descriptor& h) {
                   return h.set == slot.set && h.binding == slot.binding && h.type == d->type;
               });
    }

    // The declaration's line if the text shows it, else the first use's; a block's
    // declaration is its first member's line.
    std::string where(const glslang::TIntermSymbol& symbol) {
        const TType& type = symbol.getType();
        if (type.getBasicType() == glslang::EbtBlock) return place(type.getStruct()->front().loc);
        const std::string declared = lines_.declaration(sources_, symbol.getName().c_str());
        if (!declared.empty()) return declared;
        const auto use = uses_.firstUse.find(symbol.getName().c_str());
        return use == uses_.firstUse.end() ? std::string() : use->second;
    }

    void refuse(const glslang::TIntermSymbol& symbol, Slot slot) {
        const TType& type = symbol.getType();
        const bool block = type.getBasicType() == glslang::EbtBlock;
        const std::string storage = type.getQualifier().storage == glslang::EvqBuffer ? "buffer" : "uniform";
        const std::string what = block ? storage + " block " + type.getTypeName().c_str()
                                       : typeName(type) + " \"" + symbol.getName().c_str() + "\"";
        const std::string at = where(symbol);
        errors_.push_back((at.empty() ? sources_.front().string() : at) + ": " + what + " at set " +
                          std::to_string(slot.set) + " binding " + std::to_string(slot.binding) +
                          ": the user set takes `layout(set = 2, binding = 0) uniform Params { ... } params;` and "
                          "sampler2D textures at bindings 1 and up");
    }

    void sampler(const glslang::TIntermSymbol& symbol, Slot slot) {
        if (!used(slot)) return;  // not part of the pipeline: nothing to bind
        into_.samplers.push_back({symbol.getName().c_str(), slot.binding, where(symbol)});
    }

    void params(const glslang::TIntermSymbol& symbol);
    UserMember& member(const glslang::TTypeLoc& declared, int index, const std::set<int>& live);

    LiveUses uses_;
    const ShaderInterface& shader_;
    const ShaderInterface& host_;
    const std::vector<std::filesystem::path>& sources_;
    UserInputs& into_;
    SourceLines lines_;
    std::vector<std::string> errors_;
};

void Reflector::params(const glslang::TIntermSymbol& symbol) {
    const TType& block = symbol.getType();
    const std::set<int> live = uses_.blockMembers[symbol.getName().c_str()];
    const glslang::TTypeList& members = *block.getStruct();
    // The members carry no offsets (none is written); glslang's reflection lays them out
    // the same way: each rounded up to its alignment, the block ending after the last.
    int offset = 0;
    for (std::size_t i = 0; i < members.size(); ++i) {
        int size = 0;
        glslang::TIntermediate::updateOffset(block, *members[i].type, offset, size);
        member(members[i], static_cast<int>(i), live).offset = static_cast<uint32_t>(offset);
        offset += size;
        into_.paramsSize = static_cast<uint32_t>(offset);
    }
    // A used block over the host's size is checkInterface's error; an unused one, this.
    const Descriptor* host = nullptr;
    for (const Descriptor& h : host_.descriptors)
        if (h.set == kUserSet && h.binding == kParamsBinding) host = &h;
    if (host && !used({kUserSet, kParamsBinding}) && into_.paramsSize > host->size)
        errors_.push_back(place(members.front().loc) + ": uniform buffer \"" + block.getTypeName().c_str() +
                          "\" (set 2 binding 0) is " + std::to_string(into_.paramsSize) + " bytes, the host's " +
                          host->name + " is " + std::to_string(host->size));
}

UserMember& Reflector::member(const glslang::TTypeLoc& declared, int index, const std::set<int>& live) {
    const TType& type = *declared.type;
    UserMember m;
    m.name = type.getFieldName().c_str();
    m.where = place(declared.loc);
    m.live = live.count(index) > 0;
    const std::string prefix = m.where + ": Params member \"" + m.name + "\"";
    if (const std::optional<UserType> user = userType(type)) {
        m.type = *user;
    } else {
        errors_.push_back(prefix + " is " + typeName(type) + ": the Params block takes " + kAllowedTypes);
        return into_.members.emplace_back(std::move(m));
    }
    MemberComment comment = parseMemberComment(lines_.line(declared.loc), m.type);
    if (!comment.error.empty()) errors_.push_back(prefix + ": " + comment.error);
    m.range = comment.range;
    m.defaultValue = std::move(comment.defaultValue);
    return into_.members.emplace_back(std::move(m));
}

}  // namespace

std::string_view glslName(UserType type) {
    switch (type) {
    case UserType::Float: return "float";
    case UserType::Int: return "int";
    case UserType::Vec2: return "vec2";
    case UserType::Vec3: return "vec3";
    case UserType::Vec4: return "vec4";
    }
    return "?";
}

uint32_t componentCount(UserType type) {
    switch (type) {
    case UserType::Float:
    case UserType::Int: return 1;
    case UserType::Vec2: return 2;
    case UserType::Vec3: return 3;
    case UserType::Vec4: return 4;
    }
    return 1;
}

std::vector<std::string> reflectUserInputs(const glslang::TIntermediate& intermediate, std::span<const uint32_t> spirv,
                                           const ShaderInterface& shader, const ShaderInterface& host,
                                           const std::vector<std::filesystem::path>& sources, UserInputs& into) {
    into = {};
    Reflector reflector(intermediate, shader, host, sources, into);
    for (const glslang::TIntermSymbol* symbol : linkerObjects(intermediate)) reflector.declaration(*symbol);
    findSpecConstantReads(spirv, into);
    // frame.counts: x the light count, y the shading mode, z the interpolation, w the term.
    const std::set<int>& counts = reflector.uses().countsComponents;
    into.readsShading = into.readsShading || counts.count(1);
    into.readsInterpolation = into.readsInterpolation || counts.count(2);
    into.readsTerm = into.readsTerm || counts.count(3);
    return reflector.take();
}

}  // namespace vkphong::glsl
