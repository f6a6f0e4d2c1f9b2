// The viewer's keys, one row each: the keys, the action, and the help text that the
// panel shows and README's table repeats (a test checks README against this table).
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace vkphong::viewer {

enum class Action {
    ShadingEmissive, ShadingAmbient, ShadingDiffuse, ShadingPhong, ShadingBlinn, NextTerm,
    NextView, FewerDraws, MoreDraws,
    NextJoint, PreviousJoint,
    JointStepUp, JointStepDown, JointBigStepUp, JointBigStepDown,
    ResetCamera, FrameAll, ToggleProjection, TogglePlay, TogglePanel, ToggleLightMarkers, ReloadShaders, Screenshot, Quit,
};

// A GLFW key code, with Shift held or not.
struct Chord {
    int key;
    bool shift = false;
};

struct KeyBinding {
    std::vector<Chord> chords;
    Action action;
    std::string_view keys;  // as README and the panel name them: "Tab or ]"
    std::string_view does;
    bool repeats = false;  // held down, it acts again (arrows); toggles do not
};

std::span<const KeyBinding> keyBindings();

// The binding of a key press: an exact Shift match first, then the key alone.
const KeyBinding* bindingFor(int key, bool shift);

}  // namespace vkphong::viewer
