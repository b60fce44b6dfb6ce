// ParaView Data collection (.pvd): the list of snapshot files of one kind with their times.
#include "io/PvdCollection.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "io/AtomicFile.hpp"
#include "io/NumberText.hpp"

namespace pendular::io {

namespace {

std::string formatTime(double t) { return exactText(t); }

void checkEntry(int index, double time, const std::filesystem::path& file) {
    if (index < 0) {
        throw std::invalid_argument(file.string() + ": snapshot index " + std::to_string(index) +
                                    " is negative");
    }
    if (!std::isfinite(time)) {
        throw std::invalid_argument(file.string() + ": time of snapshot " + std::to_string(index) +
                                    " is not finite");
    }
}

}  // namespace

PvdCollection::PvdCollection(std::filesystem::path file, std::string prefix)
    : file_(std::move(file)), prefix_(std::move(prefix)) {}

std::string PvdCollection::dataFileName(int index) const {
    return prefix_ + "_" + std::to_string(index) + ".vtp";
}

void PvdCollection::add(int index, double time) {
    checkEntry(index, time, file_);
    const auto at = std::lower_bound(entries_.begin(), entries_.end(), index,
                                     [](const Entry& e, int i) { return e.index < i; });
    if (at != entries_.end() && at->index == index) {
        at->time = time;
    } else {
        entries_.insert(at, Entry{index, time});
    }
    write();
}

void PvdCollection::setEntries(std::vector<Entry> entries) {
    for (std::size_t k = 0; k < entries.size(); ++k) {
        checkEntry(entries[k].index, entries[k].time, file_);
        if (k > 0 && entries[k].index <= entries[k - 1].index) {
            throw std::invalid_argument(file_.string() +
                                        ": snapshot indices must be strictly increasing (" +
                                        std::to_string(entries[k - 1].index) + " then " +
                                        std::to_string(entries[k].index) + ")");
        }
    }
    entries_ = std::move(entries);
}

void PvdCollection::write() const {
    std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" ";
    text += std::endian::native == std::endian::big ? "byte_order=\"BigEndian\">\n"
                                                    : "byte_order=\"LittleEndian\">\n";
    text += "  <Collection>\n";
    for (const Entry& e : entries_) {
        text += "    <DataSet timestep=\"" + formatTime(e.time) +
                "\" group=\"\" part=\"0\" file=\"" + dataFileName(e.index) + "\"/>\n";
    }
    text += "  </Collection>\n</VTKFile>\n";

    AtomicFile::write(file_, text);
}

}  // namespace pendular::io
