// Keeps VTK's error and warning messages off the terminal while pendular reports failures itself.
// Internal to pendularIO (not installed): include only from .cpp files of libsrc/io.
#pragma once

#include <vtkCallbackCommand.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <string>
#include <utility>
#include <vector>

namespace pendular::io {

/// While alive, the errors and warnings of the watched VTK objects are collected instead of
/// printed: VTK would otherwise print them to stderr (through vtkLogger, with terminal colour
/// codes and a dump of the pipeline request), before pendular's own message. An object with an
/// observer for vtkCommand::ErrorEvent/WarningEvent gets the event instead of the output. Watch
/// the writer, its executive and its compressor: those are the objects a failed write reports
/// through.
class VtkErrorScope {
public:
    VtkErrorScope();
    ~VtkErrorScope();
    VtkErrorScope(const VtkErrorScope&) = delete;
    VtkErrorScope& operator=(const VtkErrorScope&) = delete;

    /// Collects object's errors and warnings until the scope ends (null: nothing to watch).
    void watch(vtkObject* object);

    /// The first message collected, without VTK's source location and object address (e.g.
    /// "Algorithm vtkXMLPolyDataWriter returned failure for request"), or "" if none was.
    std::string firstMessage() const;

private:
    vtkSmartPointer<vtkCallbackCommand> callback_;
    std::vector<std::pair<vtkSmartPointer<vtkObject>, unsigned long>> observers_;
    std::vector<std::string> messages_;
};

}  // namespace pendular::io
