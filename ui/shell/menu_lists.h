// menu_lists.h: what the menus hold besides the rows of the table of actions (ui/shell/actions.h):
// lists of things that come and go (the materials, the models, the lessons, the scene presets),
// the choices of a submenu row (Polygons (w), Shading (p)) and the widgets a menu carries (a
// light's switch, the scale and tessellation sliders). Each draws through a MenuWriter, which
// notes every item, and acts only through the ActionContext it is given: the active tutor's
// Editor and the panels' own actions (ui/lecture_panel.h, ui/lessons/lesson_panel.h).
#pragma once

namespace gt::ui {

struct ActionContext;
class MenuWriter;

// The Material, Model and Lesson menus' lists.
void material_list(ActionContext& c, MenuWriter& w);
void model_list(ActionContext& c, MenuWriter& w);
void lesson_list(ActionContext& c, MenuWriter& w);
// The Lecture menu's submenus of lists and widgets.
void scene_preset_list(ActionContext& c, MenuWriter& w);
void light_motion_list(ActionContext& c, MenuWriter& w);
void terms_list(ActionContext& c, MenuWriter& w);
void scale_list(ActionContext& c, MenuWriter& w);
// The choices of the rows w and p.
void polygon_choices(ActionContext& c, MenuWriter& w);
void shading_choices(ActionContext& c, MenuWriter& w);
// The switch (glEnable) before light `light`'s row in the Lights menu.
void light_switch(ActionContext& c, MenuWriter& w, int light);

}  // namespace gt::ui
