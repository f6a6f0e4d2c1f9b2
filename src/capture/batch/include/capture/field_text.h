// A message about a capture request, in the capture library's own words, with the
// request fields it names kept apart from its text: the library shows a field by its
// name in the request ("eye 1,2: expected X,Y,Z"); the command line installs its option
// names once (showFieldsAs) and every error and note then names the option
// ("--eye 1,2: ..."), wherever it is printed.
#pragma once

#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace vkphong::capture {

// The request fields a message can be about (RenderOptions, CaptureOptions, BatchOptions).
enum class Field {
    Width, Height, Assignments, Time, Shading, Interpolation, Term, Device, Samples, GltfCamera,
    Eye, Center, Up, Fovy, Ortho, Output, Frames, Fps, Sweeps, Params, Shard, ShardCount, Manifest, Progress,
    Uniforms, Textures, Pixel, Animation, Color, OutputDepth, OutputIds,
};

// The field's name in the request: "eye", "shardCount".
std::string fieldName(Field field);

// How messages show a field from now on: fieldName until the caller installs its own.
// Set once at start, before any message is made. One process-wide setting, as a locale
// is: messages are made deep in the capture, batch and viewer loops, and passing the
// names down would add a parameter to every call for one fact that never changes.
void showFieldsAs(std::function<std::string(Field)> show);
// The field as messages show it now.
std::string shownField(Field field);

class FieldText {
public:
    using Part = std::variant<std::string, Field>;
    FieldText() = default;
    FieldText(std::string text) : parts_{std::move(text)} {}
    FieldText(const char* text) : parts_{std::string(text)} {}
    FieldText(std::initializer_list<Part> parts) : parts_(parts) {}

    FieldText& operator+=(const FieldText& more);

    // The text, each field shown by `show`.
    std::string str(const std::function<std::string(Field)>& show) const;
    // The text as messages show it now (shownField).
    std::string str() const { return str(shownField); }

private:
    std::vector<Part> parts_;
};

}  // namespace vkphong::capture
