#include "glsl/shader_interface.h"

#include "glslang_types.h"

#include <glslang/Include/Types.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/spirv.hpp>

#include <algorithm>
#include <cstddef>
#include <map>
#include <set>
#include <utility>

namespace vkphong::glsl {
namespace fs = std::filesystem;
namespace {

using glslang::TType;

std::string text(const glslang::TString& s) {
    return s.c_str();
}

const char* scalarName(glslang::TBasicType type) {
    switch (type) {
    case glslang::EbtFloat: return "float";
    case glslang::EbtDouble: return "double";
    case glslang::EbtFloat16: return "float16_t";
    case glslang::EbtInt8: return "int8_t";
    case glslang::EbtUint8: return "uint8_t";
    case glslang::EbtInt16: return "int16_t";
    case glslang::EbtUint16: return "uint16_t";
    case glslang::EbtInt: return "int";
    case glslang::EbtUint: return "uint";
    case glslang::EbtInt64: return "int64_t";
    case glslang::EbtUint64: return "uint64_t";
    case glslang::EbtBool: return "bool";
    default: return "?";
    }
}

// The prefix of vector and matrix types: "" (vec3), "d" (dvec3), "u" (uvec3), ...
const char* vectorPrefix(glslang::TBasicType type) {
    switch (type) {
    case glslang::EbtFloat: return "";
    case glslang::EbtDouble: return "d";
    case glslang::EbtFloat16: return "f16";
    case glslang::EbtInt8: return "i8";
    case glslang::EbtUint8: return "u8";
    case glslang::EbtInt16: return "i16";
    case glslang::EbtUint16: return "u16";
    case glslang::EbtInt: return "i";
    case glslang::EbtUint: return "u";
    case glslang::EbtInt64: return "i64";
    case glslang::EbtUint64: return "u64";
    case glslang::EbtBool: return "b";
    default: return "?";
    }
}

}  // namespace

std::string typeName(const TType& type) {
    std::string name;
    if (type.isStruct()) {
        name = text(type.getTypeName());
    } else if (type.getBasicType() == glslang::EbtSampler) {
        name = text(type.getSampler().getString());
    } else if (type.getBasicType() == glslang::EbtAccStruct) {
        name = "accelerationStructureEXT";
    } else if (type.isMatrix()) {
        const int cols = type.getMatrixCols(), rows = type.getMatrixRows();
        name = std::string(vectorPrefix(type.getBasicType())) + "mat" + std::to_string(cols) +
               (cols == rows ? "" : "x" + std::to_string(rows));
    } else if (type.isVector()) {
        name = std::string(vectorPrefix(type.getBasicType())) + "vec" + std::to_string(type.getVectorSize());
    } else {
        name = scalarName(type.getBasicType());
    }
    if (const glslang::TArraySizes* sizes = type.getArraySizes())
        for (int d = 0; d < sizes->getNumDims(); ++d) {
            const int size = sizes->getDimSize(d);
            name += size == glslang::UnsizedArraySize ? "[]" : "[" + std::to_string(size) + "]";
        }
    return name;
}

namespace {

uint32_t locationCount(const TType& type);

// Locations one element of `type` takes (Vulkan's rules: 64-bit 3- and 4-vectors take two).
uint32_t elementLocations(const TType& type) {
    if (type.isStruct()) {
        uint32_t sum = 0;
        for (const glslang::TTypeLoc& member : *type.getStruct()) sum += locationCount(*member.type);
        return sum;
    }
    const glslang::TBasicType basic = type.getBasicType();
    const bool wide = basic == glslang::EbtDouble || basic == glslang::EbtInt64 || basic == glslang::EbtUint64;
    if (type.isMatrix())
        return static_cast<uint32_t>(type.getMatrixCols()) * (wide && type.getMatrixRows() > 2 ? 2u : 1u);
    return wide && type.getVectorSize() > 2 ? 2u : 1u;
}

uint32_t locationCount(const TType& type) {
    const uint32_t elements = type.isSizedArray() ? static_cast<uint32_t>(type.getCumulativeArraySize()) : 1u;
    return elements * elementLocations(type);
}

DescriptorType descriptorTypeOf(const TType& type) {
    if (type.getBasicType() == glslang::EbtBlock)
        return type.getQualifier().storage == glslang::EvqBuffer ? DescriptorType::StorageBuffer
                                                                  : DescriptorType::UniformBuffer;
    if (type.getBasicType() == glslang::EbtAccStruct) return DescriptorType::AccelerationStructure;
    if (type.getBasicType() != glslang::EbtSampler) return DescriptorType::Other;
    const glslang::TSampler& sampler = type.getSampler();
    if (sampler.isPureSampler()) return DescriptorType::Sampler;
    if (sampler.isSubpass()) return DescriptorType::InputAttachment;
    if (sampler.isImage()) return sampler.isBuffer() ? DescriptorType::StorageTexelBuffer : DescriptorType::StorageImage;
    if (sampler.isBuffer()) return DescriptorType::UniformTexelBuffer;
    return sampler.isCombined() ? DescriptorType::CombinedImageSampler : DescriptorType::SampledImage;
}

// Reflection names an instanced block's members "Block.member" and an anonymous block's
// "member"; this gives "member" (a path: "light.color") either way.
std::string memberPath(const std::string& leaf, const std::string& block) {
    const std::string base = block.substr(0, block.find('['));
    if (leaf.size() > base.size() && leaf.compare(0, base.size(), base) == 0 &&
        (leaf[base.size()] == '.' || leaf[base.size()] == '[')) {
        const std::size_t dot = leaf.find('.', base.size());
        if (dot != std::string::npos) return leaf.substr(dot + 1);
    }
    return leaf;
}

std::string topLevelName(const std::string& path) {
    return path.substr(0, path.find_first_of(".["));
}

// "file:line" of each top-level member's declaration (glslang keeps the member's loc).
std::map<std::string, std::string> memberLines(const TType& block) {
    std::map<std::string, std::string> lines;
    if (!block.isStruct()) return lines;
    for (const glslang::TTypeLoc& member : *block.getStruct())
        if (member.loc.name && member.loc.line > 0)
            lines[text(member.type->getFieldName())] = text(*member.loc.name) + ":" + std::to_string(member.loc.line);
    return lines;
}

uint32_t setOf(const glslang::TQualifier& q) {
    return q.hasSet() ? q.layoutSet : 0u;
}
uint32_t bindingOf(const glslang::TQualifier& q) {
    return q.hasBinding() ? q.layoutBinding : 0u;
}

// A block; glslang reflects an array of blocks as "U[0]", "U[1]", ...: one descriptor.
Descriptor& addBlock(ShaderInterface& into, const glslang::TObjectReflection& block) {
    const TType& type = *block.getType();
    const std::size_t bracket = block.name.find('[');
    const std::string name = block.name.substr(0, bracket);
    const uint32_t count =
        bracket == std::string::npos ? 1u : static_cast<uint32_t>(std::stoul(block.name.substr(bracket + 1))) + 1u;
    const uint32_t set = setOf(type.getQualifier()), binding = bindingOf(type.getQualifier());
    for (Descriptor& d : into.descriptors)
        if (d.set == set && d.binding == binding && d.name == name) {
            d.count = std::max(d.count, count);
            return d;
        }
    into.descriptors.push_back(
        {set, binding, descriptorTypeOf(type), name, count, static_cast<uint32_t>(std::max(block.size, 0)), {}});
    return into.descriptors.back();
}

void addVariable(std::vector<StageVariable>& into, const glslang::TObjectReflection& variable) {
    const TType& type = *variable.getType();
    const glslang::TQualifier& q = type.getQualifier();
    if (q.builtIn != glslang::EbvNone || !q.hasLocation()) return;  // gl_Position, gl_VertexIndex, ...
    into.push_back({variable.name, q.layoutLocation, typeName(type), locationCount(type)});
}

}  // namespace

bool isLiteralWord(spv::Op op, std::size_t i) {
    switch (op) {
    case spv::OpExtInst: return i == 4;           // the GLSL.std.450 instruction's number
    case spv::OpCompositeExtract: return i >= 4;  // indices
    case spv::OpCompositeInsert: return i >= 5;
    case spv::OpVectorShuffle: return i >= 5;     // components
    default: return false;
    }
}

void forEachInstruction(std::span<const uint32_t> spirv,
                        const std::function<void(spv::Op, std::span<const uint32_t>, bool)>& visit) {
    bool inFunction = false;                        // functions come last in a module
    for (std::size_t at = 5; at < spirv.size();) {  // after the header
        const auto op = static_cast<spv::Op>(spirv[at] & spv::OpCodeMask);
        const std::size_t count = spirv[at] >> spv::WordCountShift;
        if (count == 0 || at + count > spirv.size()) break;  // malformed: glslang never writes that
        inFunction = inFunction || op == spv::OpFunction;
        visit(op, spirv.subspan(at, count), inFunction);
        at += count;
    }
}

namespace {

// The locations of the Output variables that an instruction in a function (a store, an
// access chain, a call taking it as an out argument, ...) or an initializer refers to.
// A conservative "may be written": a reference that only reads still counts, but an
// output nothing refers to is certainly never written.
std::set<uint32_t> usedOutputLocations(std::span<const uint32_t> spirv) {
    std::set<uint32_t> outputs, used;
    std::map<uint32_t, uint32_t> locations;  // id -> Location decoration
    forEachInstruction(spirv, [&](spv::Op op, std::span<const uint32_t> words, bool inFunction) {
        const std::size_t count = words.size();
        if (op == spv::OpDecorate && count >= 4 && words[2] == spv::DecorationLocation) locations[words[1]] = words[3];
        if (op == spv::OpVariable && count >= 4 && words[3] == spv::StorageClassOutput) outputs.insert(words[2]);
        if (op == spv::OpVariable && count >= 5) used.insert(words[2]);  // initialized: written
        if (!inFunction || op == spv::OpLine || op == spv::OpNoLine) return;
        for (std::size_t i = 1; i < count; ++i)
            if (!isLiteralWord(op, i)) used.insert(words[i]);
    });
    std::set<uint32_t> result;
    for (const uint32_t id : outputs)
        if (used.count(id) && locations.count(id)) result.insert(locations[id]);
    return result;
}

bool byLocation(const StageVariable& a, const StageVariable& b) {
    return a.location < b.location;
}

// The push constant block's index among the uniform blocks (-1: none) and the
// "file:line" of its members.
struct PushBlock {
    int index = -1;
    std::map<std::string, std::string> lines;
};

// Push constants appear among the uniform blocks, marked push_constant, with no set
// or binding; the other uniform blocks are descriptors.
PushBlock reflectUniformBlocks(const glslang::TProgram& program, ShaderInterface& result) {
    PushBlock push;
    for (int i = 0; i < program.getNumUniformBlocks(); ++i) {
        const glslang::TObjectReflection& block = program.getUniformBlock(i);
        if (block.getType()->getQualifier().isPushConstant()) {
            push.index = i;
            result.pushBlock = block.name;
            result.pushSize = static_cast<uint32_t>(std::max(block.size, 0));
            push.lines = memberLines(*block.getType());
        } else {
            addBlock(result, block);
        }
    }
    return push;
}

// The push block's members are among the uniforms, indexed to that block; uniforms in
// no block (samplers, images, ...) are descriptors of their own.
void reflectUniforms(const glslang::TProgram& program, const PushBlock& push, ShaderInterface& result) {
    for (int i = 0; i < program.getNumUniformVariables(); ++i) {
        const glslang::TObjectReflection& uniform = program.getUniform(i);
        const TType& type = *uniform.getType();
        if (uniform.index >= 0 && uniform.index == push.index) {
            const std::string name = memberPath(uniform.name, result.pushBlock);
            const auto line = push.lines.find(topLevelName(name));
            result.push.push_back({name, static_cast<uint32_t>(std::max(uniform.offset, 0)), typeName(type),
                                   type.isMatrix() && type.getQualifier().layoutMatrix == glslang::ElmRowMajor,
                                   line == push.lines.end() ? std::string() : line->second});
        } else if (uniform.index < 0) {
            const glslang::TQualifier& q = type.getQualifier();
            const uint32_t count = type.isSizedArray()     ? static_cast<uint32_t>(type.getCumulativeArraySize())
                                   : type.isUnsizedArray() ? 0u
                                                           : 1u;
            result.descriptors.push_back({setOf(q), bindingOf(q), descriptorTypeOf(type), uniform.name, count, 0, {}});
        }
    }
    std::sort(result.push.begin(), result.push.end(),
              [](const PushMember& a, const PushMember& b) { return a.offset < b.offset; });
}

// Storage buffers, each with its top-level members' array strides.
void reflectBufferBlocks(const glslang::TProgram& program, ShaderInterface& result) {
    for (int i = 0; i < program.getNumBufferBlocks(); ++i) {
        const glslang::TObjectReflection& block = program.getBufferBlock(i);
        Descriptor& descriptor = addBlock(result, block);
        for (int v = 0; v < program.getNumBufferVariables(); ++v) {
            const glslang::TObjectReflection& variable = program.getBufferVariable(v);
            if (variable.index != i) continue;
            const std::string name = topLevelName(memberPath(variable.name, block.name));
            const bool known = std::any_of(descriptor.members.begin(), descriptor.members.end(),
                                           [&](const BufferMember& m) { return m.name == name; });
            if (!known)
                descriptor.members.push_back({name, static_cast<uint32_t>(std::max(variable.topLevelArrayStride, 0))});
        }
    }
}

// Inputs and outputs by location, each output marked if the code may write it.
void reflectStageVariables(const glslang::TProgram& program, std::span<const uint32_t> spirv,
                           ShaderInterface& result) {
    for (int i = 0; i < program.getNumPipeInputs(); ++i) addVariable(result.inputs, program.getPipeInput(i));
    for (int i = 0; i < program.getNumPipeOutputs(); ++i) addVariable(result.outputs, program.getPipeOutput(i));
    const std::set<uint32_t> used = usedOutputLocations(spirv);
    for (StageVariable& output : result.outputs) output.used = used.count(output.location) > 0;
    std::sort(result.inputs.begin(), result.inputs.end(), byLocation);
    std::sort(result.outputs.begin(), result.outputs.end(), byLocation);
}

// The host's vertex attributes and colour attachment are float formats: a float, vec2,
// vec3 or vec4 reads or writes them (missing components read as 0, w as 1).
bool isFloatVector(const std::string& type) {
    return type == "float" || type == "vec2" || type == "vec3" || type == "vec4";
}

std::string hostPushList(const ShaderInterface& host) {
    std::string list;
    for (const PushMember& m : host.push)
        list += (list.empty() ? "" : ", ") + m.name + " at " + std::to_string(m.offset) + " " + m.type;
    return list;
}

// Consecutive bindings of one kind and name read as one entry: "set 2 bindings 1-8 ...".
std::string hostDescriptorList(const ShaderInterface& host) {
    std::string list;
    const auto& all = host.descriptors;
    for (std::size_t i = 0; i < all.size();) {
        const Descriptor& d = all[i];
        std::size_t end = i + 1;
        while (end < all.size() && all[end].set == d.set && all[end].binding == all[end - 1].binding + 1 &&
               all[end].type == d.type && all[end].name == d.name)
            ++end;
        const std::string bindings = end - i == 1 ? " binding " + std::to_string(d.binding)
                                                  : " bindings " + std::to_string(d.binding) + "-" +
                                                        std::to_string(all[end - 1].binding);
        list += (list.empty() ? "" : ", ") + std::string("set ") + std::to_string(d.set) + bindings + " " +
                std::string(describe(d.type)) + " " + d.name;
        i = end;
    }
    return list;
}

std::string locationRange(const StageVariable& v) {
    if (v.locations <= 1) return "location " + std::to_string(v.location);
    return "locations " + std::to_string(v.location) + "-" + std::to_string(v.location + v.locations - 1);
}

std::string variableList(const std::vector<StageVariable>& variables) {
    std::string list;
    for (const StageVariable& v : variables)
        list += (list.empty() ? "" : ", ") + locationRange(v) + " " + v.type + " " + v.name;
    return list.empty() ? "nothing" : list;
}

std::string quoted(const std::string& name) {
    return "\"" + name + "\"";
}

class Errors {
public:
    explicit Errors(const fs::path& file) : file_(file.string()) {}
    // `where` ("file:line") when glslang knows the declaration's line, else the file.
    void add(const std::string& message, const std::string& where = {}) {
        list_.push_back((where.empty() ? file_ : where) + ": " + message);
    }
    std::vector<std::string> take() { return std::move(list_); }

private:
    std::string file_;
    std::vector<std::string> list_;
};

void checkPush(const ShaderInterface& shader, const ShaderInterface& host, Errors& errors) {
    if (shader.pushBlock.empty()) return;
    if (shader.pushSize > host.pushSize)
        errors.add("push constant block " + quoted(shader.pushBlock) + " is " + std::to_string(shader.pushSize) +
                   " bytes, the host's " + host.pushBlock + " range is " + std::to_string(host.pushSize));
    for (const PushMember& m : shader.push) {
        const std::string member = "push constant member " + quoted(m.name);
        const auto h = std::find_if(host.push.begin(), host.push.end(),
                                    [&](const PushMember& candidate) { return candidate.name == m.name; });
        if (h == host.push.end()) {
            errors.add(member + " (" + m.type + " at offset " + std::to_string(m.offset) +
                           ") does not exist on the host (host: " + hostPushList(host) + ")",
                       m.where);
            continue;
        }
        if (m.offset != h->offset)
            errors.add(member + " is at offset " + std::to_string(m.offset) + ", the host puts it at " +
                           std::to_string(h->offset),
                       m.where);
        if (m.type != h->type) errors.add(member + " is " + m.type + ", the host's is " + h->type, m.where);
        if (m.rowMajor) errors.add(member + " is row_major, the host writes column-major matrices", m.where);
    }
}

void checkDescriptors(const ShaderInterface& shader, const ShaderInterface& host, Errors& errors) {
    for (const Descriptor& d : shader.descriptors) {
        const std::string place = "set " + std::to_string(d.set) + " binding " + std::to_string(d.binding);
        const std::string slot = "descriptor " + place;
        const std::string what = std::string(describe(d.type)) + " " + quoted(d.name);
        const auto h = std::find_if(host.descriptors.begin(), host.descriptors.end(), [&](const Descriptor& c) {
            return c.set == d.set && c.binding == d.binding;
        });
        if (h == host.descriptors.end()) {
            errors.add(slot + " (" + what + ") does not exist on the host (host: " + hostDescriptorList(host) + ")");
            continue;
        }
        const std::string hostWhat = std::string(describe(h->type)) + " (" + h->name + ")";
        if (d.type != h->type) {
            errors.add(slot + " is a " + what + ", the host binds a " + hostWhat + " there");
            continue;
        }
        if (d.count != 1)
            errors.add(slot + " (" + what + ") is " +
                       (d.count == 0 ? std::string("a runtime-sized array") : "an array of " + std::to_string(d.count)) +
                       ", the host binds one " + hostWhat);
        if (d.type == DescriptorType::UniformBuffer && d.size > h->size)
            errors.add(what + " (" + place + ") is " + std::to_string(d.size) + " bytes, the host's " + h->name +
                       " is " + std::to_string(h->size));
        if (d.type == DescriptorType::StorageBuffer && !h->members.empty()) {
            const uint32_t stride = h->members.front().arrayStride;
            for (const BufferMember& m : d.members) {
                if (m.arrayStride == stride) continue;
                errors.add(what + " (" + place + ") member " + quoted(m.name) +
                           (m.arrayStride == 0 ? std::string(" is not an array")
                                               : " has a " + std::to_string(m.arrayStride) + "-byte stride") +
                           ", the host's " + h->name + " buffer is one array " + quoted(h->members.front().name) +
                           " of " + std::to_string(stride) + "-byte elements");
            }
        }
    }
}

void checkVertexInputs(const ShaderInterface& shader, const ShaderInterface& host, Errors& errors) {
    for (const StageVariable& input : shader.inputs) {
        const std::string what = "vertex input " + quoted(input.name) + " at location " + std::to_string(input.location);
        const auto h = std::find_if(host.inputs.begin(), host.inputs.end(),
                                    [&](const StageVariable& c) { return c.location == input.location; });
        if (h == host.inputs.end())
            errors.add(what + " does not exist (host: " + variableList(host.inputs) + ")");
        else if (!isFloatVector(input.type))
            errors.add(what + " is " + input.type + ", the host provides " + h->type + " " + h->name +
                       " there (read it as float, vec2, vec3 or vec4)");
    }
}

void checkColorOutputs(const ShaderInterface& shader, const ShaderInterface& host, Errors& errors) {
    const StageVariable& color = host.outputs.front();
    const std::string mustWrite = "location " + std::to_string(color.location) +
                                  " must be written (the host's colour attachment; else it holds undefined values)";
    const auto written = std::find_if(shader.outputs.begin(), shader.outputs.end(),
                                      [&](const StageVariable& v) { return v.location == color.location; });
    if (written == shader.outputs.end())
        errors.add("no fragment output at location " + std::to_string(color.location) + ": " + mustWrite);
    else if (!written->used)
        errors.add("fragment output " + quoted(written->name) + " is never written: " + mustWrite);
    for (const StageVariable& output : shader.outputs) {
        const std::string what = "fragment output " + quoted(output.name);
        if (output.location != color.location)
            errors.add(what + " at location " + std::to_string(output.location) +
                       " has no colour attachment (the host renders to one, at location " +
                       std::to_string(color.location) + ")");
        else if (!isFloatVector(output.type))
            errors.add(what + " is " + output.type +
                       ", the host's colour attachment (8-bit UNORM) takes float, vec2, vec3 or vec4");
    }
}

}  // namespace

std::string_view describe(DescriptorType type) {
    switch (type) {
    case DescriptorType::UniformBuffer: return "uniform buffer";
    case DescriptorType::StorageBuffer: return "storage buffer";
    case DescriptorType::CombinedImageSampler: return "combined image sampler";
    case DescriptorType::SampledImage: return "sampled image";
    case DescriptorType::Sampler: return "sampler";
    case DescriptorType::StorageImage: return "storage image";
    case DescriptorType::UniformTexelBuffer: return "uniform texel buffer";
    case DescriptorType::StorageTexelBuffer: return "storage texel buffer";
    case DescriptorType::InputAttachment: return "input attachment";
    case DescriptorType::AccelerationStructure: return "acceleration structure";
    case DescriptorType::Other: break;
    }
    return "descriptor";
}

std::optional<ShaderInterface> reflectInterface(glslang::TProgram& program, std::span<const uint32_t> spirv) {
    // All members of a used block (offsets need every one), all declared inputs and
    // outputs (Vulkan matches declared ones), inputs of a stage without a vertex stage.
    const int options = EShReflectionSeparateBuffers | EShReflectionAllBlockVariables | EShReflectionIntermediateIO |
                        EShReflectionAllIOVariables;
    if (!program.buildReflection(options)) return std::nullopt;
    ShaderInterface result;
    const PushBlock push = reflectUniformBlocks(program, result);
    reflectUniforms(program, push, result);
    reflectBufferBlocks(program, result);
    std::sort(result.descriptors.begin(), result.descriptors.end(), [](const Descriptor& a, const Descriptor& b) {
        return std::pair(a.set, a.binding) < std::pair(b.set, b.binding);
    });
    reflectStageVariables(program, spirv, result);
    return result;
}

std::vector<std::string> checkInterface(const fs::path& file, ShaderStage stage, const ShaderInterface& shader,
                                        const ShaderInterface& host) {
    Errors errors(file);
    checkPush(shader, host, errors);
    checkDescriptors(shader, host, errors);
    if (stage == ShaderStage::Vertex)
        checkVertexInputs(shader, host, errors);
    else
        checkColorOutputs(shader, host, errors);
    return errors.take();
}

std::vector<std::string> checkVaryings(const fs::path& fragmentFile, const ShaderInterface& fragment,
                                       const std::string& vertexName, const ShaderInterface& vertex) {
    Errors errors(fragmentFile);
    for (const StageVariable& input : fragment.inputs) {
        const std::string what = "fragment input " + quoted(input.name) + " at location " + std::to_string(input.location);
        const auto output = std::find_if(vertex.outputs.begin(), vertex.outputs.end(),
                                         [&](const StageVariable& c) { return c.location == input.location; });
        if (output == vertex.outputs.end())
            errors.add(what + " is not written by " + vertexName + " (it writes " + variableList(vertex.outputs) + ")");
        else if (output->type != input.type)
            errors.add(what + " is " + input.type + ", " + vertexName + " writes " + output->type + " " + output->name +
                       " there");
    }
    return errors.take();
}

}  // namespace vkphong::glsl
