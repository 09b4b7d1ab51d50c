// student_name_dialog.cpp: see student_name_dialog.h.
#include "ui/lessons/student_name_dialog.h"

#include <imgui.h>

#include <cstdio>

#include "core/lessons/answers.h"

namespace gt::ui {

void StudentNameDialog::ask(const std::string& current, std::function<void(const std::string&)> accepted) {
    std::snprintf(name_, sizeof name_, "%s", current.c_str());
    accepted_ = std::move(accepted);
    error_.clear();
    requested_ = true;
}

void StudentNameDialog::draw(unsigned error_colour) {
    static const std::string id = std::string(kTitle) + "###student_name";
    if (requested_) {
        requested_ = false;
        open_ = true;
        ImGui::OpenPopup(id.c_str());
    }
    if (!open_) return;
    // Its height follows what it holds (a refusal adds a line), every frame.
    ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 32, 0), ImGuiCond_Always);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(id.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) {
        open_ = false;  // closed from its title bar
        return;
    }
    ImGui::TextWrapped("Your name, as your lecturer's gradebook should show it. It is written in every answers file "
                       "you save from now on; leave it empty for none.");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(-1);
    const bool enter = ImGui::InputText("##student_name", name_, sizeof name_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (!error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, error_colour);
        ImGui::TextWrapped("%s", error_.c_str());
        ImGui::PopStyleColor();
    }
    bool done = false;
    if (ImGui::Button("OK") || enter) {
        const std::string name = name_;
        if (const std::string why = student_name_problem(name); !why.empty()) {
            error_ = "This name " + why + ".";
        } else {
            error_.clear();
            done = true;
            if (accepted_) accepted_(name);
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) done = true;
    if (done) {
        ImGui::CloseCurrentPopup();
        open_ = false;
    }
    ImGui::EndPopup();
}

}  // namespace gt::ui
