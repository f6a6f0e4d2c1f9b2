#include "capture/playground_inputs.h"

#include "capture/errors.h"

#include "import/texture.h"

#include <algorithm>
#include <cmath>

namespace vkphong::capture {
namespace {

std::string samplerList(const glsl::UserInputs& user) {
    std::string list;
    for (const glsl::UserSampler& s : user.samplers) list += (list.empty() ? "" : ", ") + s.name;
    return list.empty() ? "the shaders sample none" : "samplers: " + list;
}

BoundTexture bind(const TextureOption& option, const glsl::UserInputs& user) {
    const auto sampler = std::find_if(user.samplers.begin(), user.samplers.end(),
                                      [&](const glsl::UserSampler& s) { return s.name == option.name; });
    if (sampler == user.samplers.end())
        throw UsageError({Field::Textures, " " + option.name + ": unknown texture (" + samplerList(user) + ")"});
    scene::Texture image;
    try {
        image = import::loadTextureFile(option.file);
    } catch (const std::runtime_error& e) {
        throw UsageError({Field::Textures, " " + option.name + ": " + e.what()});
    }
    image.srgb = option.srgb;                // as stored, unless the option says sRGB
    image.sampler.mipmaps = false;           // texel for texel: a shader's input, not a painted surface
    return {sampler->binding, option.file, std::move(image)};
}

void rangesFromParameters(glsl::UserInputs& user, std::span<const scene::Parameter> parameters) {
    for (glsl::UserMember& m : user.members) {
        const auto p = std::find_if(parameters.begin(), parameters.end(),
                                    [&](const scene::Parameter& q) { return q.name == m.name; });
        if (p == parameters.end()) continue;
        if (!m.range && p->min && p->max) m.range = glsl::UserRange{*p->min, *p->max};
        const bool scalar = glsl::componentCount(m.type) == 1;
        if (m.defaultValue.empty() && scalar && (m.type != glsl::UserType::Int || p->value == std::round(p->value)))
            m.defaultValue = {p->value};
    }
}

}  // namespace

TextureOption parseTextureOption(const std::string& text) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw UsageError({Field::Textures, " \"" + text + "\": expected NAME=FILE.png or NAME=FILE.png:srgb"});
    TextureOption option{text.substr(0, eq), text.substr(eq + 1), false};
    std::string file = option.file.string();
    if (file.size() > 5 && file.ends_with(":srgb")) {
        option.srgb = true;
        option.file = file.substr(0, file.size() - 5);
    }
    return option;
}

PlaygroundInputs playgroundInputs(const RenderOptions& options, const glsl::UserInputs& user,
                                  std::span<const scene::Parameter> parameters) {
    PlaygroundInputs inputs;
    inputs.user = user;
    rangesFromParameters(inputs.user, parameters);
    inputs.values.adopt(inputs.user);
    for (const std::string& text : options.uniforms) {
        try {
            const auto [name, value] = glsl::parseUniform(text);
            inputs.values.set(name, value);
        } catch (const glsl::UserValueError& e) {
            throw UsageError({Field::Uniforms, " " + std::string(e.what())});
        }
    }
    for (const std::string& text : options.textures) inputs.textures.push_back(bind(parseTextureOption(text), user));
    for (const glsl::UserSampler& s : user.samplers) {
        const bool bound = std::any_of(inputs.textures.begin(), inputs.textures.end(),
                                       [&](const BoundTexture& t) { return t.binding == s.binding; });
        if (!bound)
            throw UsageError("sampler2D " + s.name + " (" + s.where + ") is bound by nothing: give " +
                             FieldText{Field::Textures, " " + s.name + "=FILE.png"}.str());
    }
    return inputs;
}

render::UserSetContents userSetContents(const PlaygroundInputs& inputs) {
    render::UserSetContents contents{inputs.values.bytes(), {}};
    for (const BoundTexture& t : inputs.textures) contents.textures.push_back({t.binding, t.image});
    return contents;
}

}  // namespace vkphong::capture
