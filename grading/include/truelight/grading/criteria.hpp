// The criteria of the TP2 statement that a picture can show (docs/GRADING.md), declared once:
// the statement's id, a title, and the statement's own sentence the verdict rests on (quoted from
// tp2-statement-fr.txt, E-lines first, then the directive or annex sentence that says how). And
// which criteria each known cause breaks: the diagnosis's hypotheses and region causes.
#pragma once

#include <string>
#include <vector>

namespace truelight::grading {

struct Criterion {
  const char* id;         // "E10", or "SKY" where the statement gives no number
  const char* title;      // English, for the summary's column
  const char* statement;  // the statement's sentences, in French, verbatim
};

// In the statement's order (E5 ... E17, then the skybox).
const std::vector<Criterion>& criteria();
// nullptr for an unknown id.
const Criterion* findCriterion(const std::string& id);

// "E10,E11" -> {"E10", "E11"}; throws std::invalid_argument naming an unknown id and listing
// the known ones.
std::vector<std::string> parseCriterionList(const std::string& text);

// The ids a cause breaks: a hypothesis (rt_reference's names, "cel-levels-N" included), a region
// cause ("glass-order", "outline") or a combination "a+b" (the union). Empty for a valid
// choice (Blinn) and for a name this table does not know.
std::vector<std::string> criteriaBrokenBy(const std::string& cause);

}  // namespace truelight::grading
