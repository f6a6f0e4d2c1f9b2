// The viewer's input state without a window: joint parameters, the shading mode and
// the panel, changed by the same calls from sliders and from keys, so the key bindings
// and clamping are unit tested on synthetic key presses.
#pragma once

#include "scene.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vkphong::scene {

// The keys the viewer binds; the window layer maps GLFW keys onto these.
enum class Key { Digit0, Digit1, Digit2, Digit3, Tab, ShiftTab, LeftBracket, RightBracket, Left, Right, Up, Down, R, F1, F5, F12 };

// What a key asks of the viewer beyond the state held here.
enum class KeyAction { None, ResetCamera, ReloadShaders, Screenshot };

class Controls {
public:
    // `shadingModes` (at least 1) modes exist; an `initialShading` beyond them picks
    // the last one. Values start at the scene's, the first parameter is selected and
    // the panel is visible.
    Controls(const Scene& scene, std::uint32_t shadingModes, std::uint32_t initialShading);

    // Sliders and keys both go through this: clamped to the parameter's min/max where
    // it has them. An index out of range or a non-finite value is ignored.
    void setParameter(std::size_t index, float value);
    const std::vector<float>& parameterValues() const { return values_; }  // what traverse() takes
    const std::vector<Parameter>& parameters() const { return parameters_; }  // names, ranges

    // The parameter the arrow keys move; an index out of range is ignored.
    std::size_t selectedParameter() const { return selected_; }
    void selectParameter(std::size_t index);

    // The amount Left/Right add: (max - min) / 100 with both bounds; otherwise 1 when
    // the scene's value has magnitude >= 10 (an angle in degrees), else 0.1.
    float step(std::size_t index) const;

    std::uint32_t shading() const { return shading_; }
    void setShading(std::uint32_t mode);  // ignored if mode >= shadingModes
    std::uint32_t shadingModes() const { return shadingModes_; }

    bool panelVisible() const { return panelVisible_; }
    void setPanelVisible(bool visible) { panelVisible_ = visible; }

    // 0..3 pick that shading mode (if it exists); Tab and ']' select the next parameter,
    // ShiftTab and '[' the previous, wrapping; Right/Left add +-1 step, Up/Down +-10
    // steps, clamped; F1 toggles the panel; R asks for ResetCamera, F5 ReloadShaders,
    // F12 Screenshot.
    KeyAction handleKey(Key key);

    // After a scene reload: parameters that still exist by name keep their values
    // (clamped to the new ranges), new ones take the scene's value, and the selection
    // stays on the same name if it still exists, else on the first parameter.
    void adoptScene(const Scene& scene);

private:
    void selectNext(std::ptrdiff_t delta);  // wrapping
    void nudge(float steps);                // the selected parameter by steps * step()

    std::vector<Parameter> parameters_;  // as in the scene: value is the scene's value
    std::vector<float> values_;          // current values, parameters_ order
    std::size_t selected_ = 0;
    std::uint32_t shadingModes_ = 1, shading_ = 0;
    bool panelVisible_ = true;
};

}  // namespace vkphong::scene
