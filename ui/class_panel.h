#pragma once
#include <string>
#include <vector>

#include "core/scene.h"
#include "ui/commands.h"
#include "ui/curve_editor.h"
#include "ui/file_request.h"
#include "ui/layout_probe.h"
#include "ui/subclass_sizes.h"

namespace fsot::ui {

struct ClassPanelState {
    int selected = 0;
    int gesture = 0;  // counts drags and text edits, one undo entry each
    CurveEditorState curve;
    int preset_steps = 4;

    // An edited function that validation refused (say its maximum fell below 1): the editor
    // keeps showing it with the reason until it is fixed or reverted; the scene keeps its
    // last valid function meanwhile.
    bool has_draft = false;
    int draft_class = -1;
    ClassFunction draft;
    std::string draft_error;

    std::string image_path;  // the target image path being typed
    int image_path_class = -1;
    bool image_path_editing = false;
    int count_edit = 0;  // the point count being typed

    std::string sizes_key;  // what `sizes` was computed for
    std::vector<SubclassSize> sizes;
};

// The class the editors show: the selection, kept within the scene's classes.
int shown_class(const ClassPanelState& state, const Scene& scene);

// The class editor: the scene's point count and classes (add, remove, rename, weight), the
// selected class's function (type, presets, the curve widget, its subclass sizes) and its
// target (uniform, an image channel, a mixture).
void class_panel(ClassPanelState& state, const Scene& scene, CommandQueue& commands,
                 FileRequests& files, LayoutProbe* probe);

}  // namespace fsot::ui
