#include "viewer/key_bindings.h"

#include <GLFW/glfw3.h>

namespace vkphong::viewer {

std::span<const KeyBinding> keyBindings() {
    static const std::vector<KeyBinding> table{
        {{{GLFW_KEY_0}}, Action::ShadingEmissive, "0", "shading: emissive (I = ke)"},
        {{{GLFW_KEY_1}}, Action::ShadingAmbient, "1", "shading: ambient (+ ka La)"},
        {{{GLFW_KEY_2}}, Action::ShadingDiffuse, "2", "shading: diffuse (+ kd Ld max(0, L.N))"},
        {{{GLFW_KEY_3}}, Action::ShadingPhong, "3", "shading: phong (+ ks Ld max(0, R.V)^n)"},
        {{{GLFW_KEY_4}}, Action::ShadingBlinn, "4", "shading: blinn (+ ks Ld max(0, N.H)^n)"},
        {{{GLFW_KEY_T}}, Action::NextTerm, "T", "term: all, ke, ka La, diffuse, specular (the image shows that term alone; cycles)"},
        {{{GLFW_KEY_V}}, Action::NextView, "V", "image: lit, depth (near white), draw IDs (a colour per draw; cycles)"},
        {{{GLFW_KEY_COMMA}}, Action::FewerDraws, ",", "draw stepping: one draw fewer (the last one drawn is outlined with the panel)", true},
        {{{GLFW_KEY_PERIOD}}, Action::MoreDraws, ".", "draw stepping: one draw more (up to all of them)", true},
        {{{GLFW_KEY_TAB}, {GLFW_KEY_RIGHT_BRACKET}}, Action::NextJoint, "Tab or ]",
         "select the next joint parameter (wraps)"},
        {{{GLFW_KEY_TAB, true}, {GLFW_KEY_LEFT_BRACKET}}, Action::PreviousJoint, "Shift+Tab or [",
         "select the previous joint parameter (wraps)"},
        {{{GLFW_KEY_RIGHT}}, Action::JointStepUp, "Right", "move the selected parameter up one step", true},
        {{{GLFW_KEY_LEFT}}, Action::JointStepDown, "Left", "move the selected parameter down one step", true},
        {{{GLFW_KEY_UP}}, Action::JointBigStepUp, "Up", "move the selected parameter up ten steps", true},
        {{{GLFW_KEY_DOWN}}, Action::JointBigStepDown, "Down", "move the selected parameter down ten steps", true},
        {{{GLFW_KEY_R}}, Action::ResetCamera, "R", "reset to the scene's camera"},
        {{{GLFW_KEY_F}}, Action::FrameAll, "F",
         "frame all: fit the camera to what is drawn at the current slider values, keeping the view direction"},
        {{{GLFW_KEY_O}}, Action::ToggleProjection, "O",
         "switch between perspective and orthographic; what lies at the orbit centre keeps its size"},
        {{{GLFW_KEY_SPACE}}, Action::TogglePlay, "Space", "play or pause the scene's animation"},
        {{{GLFW_KEY_F1}}, Action::TogglePanel, "F1", "hide or show the panel"},
        {{{GLFW_KEY_L}}, Action::ToggleLightMarkers, "L",
         "show or hide the light markers (a dot per light, spot cones, arrows towards directional lights; drawn with the panel)"},
        {{{GLFW_KEY_F5}}, Action::ReloadShaders, "F5", "recompile and reload the shaders now"},
        {{{GLFW_KEY_F12}}, Action::Screenshot, "F12",
         "write the frame on screen to SCENE-0001.png beside the scene (the next free number)"},
        {{{GLFW_KEY_ESCAPE}}, Action::Quit, "Esc", "quit"},
    };
    return table;
}

const KeyBinding* bindingFor(int key, bool shift) {
    const KeyBinding* loose = nullptr;
    for (const KeyBinding& binding : keyBindings()) {
        for (const Chord& chord : binding.chords) {
            if (chord.key != key) continue;
            if (chord.shift == shift) return &binding;
            if (!chord.shift) loose = &binding;  // Shift+digit still picks the mode
        }
    }
    return loose;
}

}  // namespace vkphong::viewer
