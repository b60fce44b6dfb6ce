// Keeps VTK's error and warning messages off the terminal while pendular reports failures itself.
#include "io/VtkErrorScope.hpp"

#include <vtkCommand.h>

#include <regex>

namespace pendular::io {

namespace {

void collect(vtkObject* /*caller*/, unsigned long /*event*/, void* clientData, void* callData) {
    auto* messages = static_cast<std::vector<std::string>*>(clientData);
    if (callData != nullptr) messages->emplace_back(static_cast<const char*>(callData));
}

}  // namespace

VtkErrorScope::VtkErrorScope() : callback_(vtkSmartPointer<vtkCallbackCommand>::New()) {
    callback_->SetCallback(collect);
    callback_->SetClientData(&messages_);
}

VtkErrorScope::~VtkErrorScope() {
    for (auto& [object, tag] : observers_) object->RemoveObserver(tag);
}

void VtkErrorScope::watch(vtkObject* object) {
    if (object == nullptr) return;
    for (const auto event : {vtkCommand::ErrorEvent, vtkCommand::WarningEvent}) {
        observers_.emplace_back(object, object->AddObserver(event, callback_));
    }
}

std::string VtkErrorScope::firstMessage() const {
    if (messages_.empty()) return "";
    // "ERROR: In <file>, line <n>\n<Class> (0x...): <text>\n<details>...": keep <text>'s first
    // line, without object addresses.
    std::string text = messages_.front();
    if (text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0) {
        const auto eol = text.find('\n');
        text = eol == std::string::npos ? "" : text.substr(eol + 1);
    }
    text = text.substr(0, text.find('\n'));
    if (const auto colon = text.find("): "); colon != std::string::npos) {
        text = text.substr(colon + 3);
    }
    text = std::regex_replace(text, std::regex(R"(\s*\(0x[0-9a-fA-F]+\))"), "");
    return text;
}

}  // namespace pendular::io
