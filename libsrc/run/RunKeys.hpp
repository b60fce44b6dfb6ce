// The names that a run's outputs share with their readers: series columns and summary keys.
#pragma once

namespace pendular::run::keys {

// Columns of postProcessing/series.csv and series.h5 (defined in SeriesColumns).
inline constexpr const char* time = "time";
inline constexpr const char* strain = "strain";
inline constexpr const char* qcondX = "qcondX";
inline constexpr const char* qcondY = "qcondY";
inline constexpr const char* qcondZ = "qcondZ";
inline constexpr const char* qconvX = "qconvX";
inline constexpr const char* qconvY = "qconvY";
inline constexpr const char* qconvZ = "qconvZ";
inline constexpr const char* fittedGradient = "fittedGradient";
inline constexpr const char* pkStar = "pkStar";
inline constexpr const char* granularTemperatureStar = "granularTemperatureStar";
inline constexpr const char* balanceRelError = "BalanceRelError";  ///< after the quantity's name
inline constexpr const char* maxOverlapOverDiameter = "maxOverlapOverDiameter";
inline constexpr const char* pullingBridgesPerParticle = "pullingBridgesPerParticle";

// Series columns that are also averaged into summary.json (with "<key>Error").
inline constexpr const char* qcondStar = "qcondStar";
inline constexpr const char* qconvStar = "qconvStar";
inline constexpr const char* qcondStarFitted = "qcondStarFitted";
inline constexpr const char* qconvStarFitted = "qconvStarFitted";
inline constexpr const char* Zc = "Zc";
inline constexpr const char* Zb = "Zb";
inline constexpr const char* pcStar = "pcStar";
inline constexpr const char* sigmaxyStar = "sigmaxyStar";
inline constexpr const char* capillaryForceStar = "capillaryForceStar";
/// The average of the granularTemperatureStar column.
inline constexpr const char* granularTemperature = "granularTemperature";

// Other keys of summary.json that more than one run writes.
inline constexpr const char* errorSuffix = "Error";
inline constexpr const char* application = "application";
inline constexpr const char* model = "model";
inline constexpr const char* inputs = "inputs";
inline constexpr const char* defaultedInputs = "defaultedInputs";
inline constexpr const char* unusedInputs = "unusedInputs";
inline constexpr const char* particleCount = "N";
inline constexpr const char* threads = "threads";
inline constexpr const char* phi = "phi";
inline constexpr const char* gammaStar = "gammaStar";
inline constexpr const char* samples = "samples";
inline constexpr const char* steps = "steps";
inline constexpr const char* particleSteps = "particleSteps";
inline constexpr const char* wallTime = "wallTime";
inline constexpr const char* particleStepsPerSecond = "particleStepsPerSecond";
inline constexpr const char* qcondStarTheory = "qcondStarTheory";

}  // namespace pendular::run::keys
