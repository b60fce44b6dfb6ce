// What defines a run: the values a case gave, kept in the checkpoint and compared on --restart.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "io/CaseDictionary.hpp"
#include "io/CheckpointFile.hpp"
#include "io/CheckpointWriter.hpp"

namespace pendular::run {

/// The inputs of a run are every value its application read from the case, defaults included
/// (io::CaseDictionary::usedValues, numbers in canonical form). A checkpoint stores them with
/// the application's name; `--restart` compares them with the case plus `--set` and refuses,
/// before anything is written, a continuation that would not be the same run:
///  - a checkpoint of another application, or one without stored inputs;
///  - any changed value other than run control. Run control is run.endStrain, run.maxStrain,
///    run.steadyTolerance, run.threads, run.innerSkin (results do not depend on it) and
///    write.*; run.averageFromStrain may change only while no average has started and not to
///    below the checkpoint's strain (the samples before it were not taken). Every changed key
///    is listed with its old and new value;
///  - an end strain at or below the checkpoint's strain (nothing would be left to run);
///  - the continuation of a run that converged (run.endStrain = auto) at the same or a looser
///    run.steadyTolerance: it would stop where it stands. A run that stopped at run.maxStrain
///    continues once run.maxStrain is raised (with any tolerance).
class RunInputs {
public:
    /// Takes the inputs from a dictionary that every consumer has read.
    explicit RunInputs(const io::CaseDictionary& dict);

    /// summary.json's `inputs`: every key given (as written) and every default used.
    const nlohmann::json& summaryEntries() const { return summary_; }
    /// summary.json's `defaultedInputs`: the keys that took their default.
    const nlohmann::json& defaultedKeys() const { return defaulted_; }
    /// summary.json's `unusedInputs`: keys given but not read (coefficients of models the case
    /// does not use, kept for sweeps that switch models).
    const nlohmann::json& unusedKeys() const { return unused_; }

    /// Writes the application and the inputs into the checkpoint (`run/application`,
    /// `run/inputs`, a JSON object of key -> canonical value).
    void save(io::CheckpointWriter& w, const std::string& application) const;

    /// Where the checkpoint stands, for the rules on the end and averaging strains.
    struct Checkpointed {
        double strain = 0.0;            ///< strain of the checkpointed state
        bool averagingStarted = false;  ///< any averaged sample taken
        std::string endCriterion = {};  ///< how the run ended (StateCheckpoint::End); "" on the way
    };
    /// Throws io::InputError naming the checkpoint and every violation (see the class comment).
    void checkRestart(const io::CheckpointFile& f, const std::string& application,
                      const Checkpointed& at) const;

    /// Keys that may change on restart whatever their value.
    static bool isRunControl(const std::string& key);

private:
    nlohmann::json used_;  // key -> canonical value
    nlohmann::json summary_, defaulted_, unused_;
};

}  // namespace pendular::run
