// Heat model "none": temperatures are not transported.
#pragma once

#include <string_view>

#include "core/Dictionary.hpp"
#include "transfer/heat/HeatContext.hpp"

namespace pendular::transfer {

/// Heat model `none`: temperatures stay as they are and the pair heat rates are zero. The
/// `none` entry of the heat kind.
///
/// Case keys (constant/transferProperties): heat.model = none (the default); no coefficients.
class NoHeat {
public:
    static constexpr std::string_view typeName = "none";

    /// No coefficients.
    struct Coefficients {};

    NoHeat() = default;
    explicit NoHeat(const Coefficients& c) : c_(c) {}
    /// Factory of the registry; reads nothing.
    static NoHeat read(const core::Dictionary& dict, const HeatContext& context);

    const Coefficients& coefficients() const { return c_; }

private:
    Coefficients c_;
};

}  // namespace pendular::transfer
