#pragma once
// A finished condition's result beside its images (OUT/NN-name.result.json), so that an
// interrupted study resumes at its first unfinished condition (`imphoton study --resume`):
// every number of the StudyResult, exactly, and the identity of what produced it — digests of
// the study file and of the condition's scene, the time and the render overrides. A condition
// whose identity has changed since is rendered again.
#include <optional>
#include <string>

#include "imphoton/study/run_study.h"

namespace imphoton::study {

std::string conditionIdentity(const Study& study, const StudyCondition& condition,
                              const StudyRunOptions& options);

/// The result file's text (JSON; every number reads back exactly).
std::string conditionResultText(const std::string& identity, const StudyResult& result);
void writeConditionResult(const std::string& path, const std::string& identity,
                          const StudyResult& result);

/// The result saved at `path` for `identity`, without its picture (StudyResult::view, which the
/// caller reads back from the EXR); none when there is no file or it was written for another
/// identity. Throws InputError naming the file when it is damaged.
std::optional<StudyResult> readConditionResult(const std::string& path,
                                               const std::string& identity);
/// The same from the text of a result (`path` names it in messages).
std::optional<StudyResult> parseConditionResult(const std::string& text, const std::string& path,
                                                const std::string& identity);

}  // namespace imphoton::study
