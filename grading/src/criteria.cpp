#include "truelight/grading/criteria.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

namespace truelight::grading {

const std::vector<Criterion>& criteria() {
  static const std::vector<Criterion> kCriteria = {
      {"E5", "glass: transparent, tinting, drawn in order",
       "E5. Les vitres de la voiture sont transparentes. Elles teintent la vue et sont dessinées "
       "dans l'ordre. [1 pt] N'oublier pas d'utiliser la transparence dans la couleur finale du "
       "fragment (dans le shader)."},
      {"E6", "outline drawn with the stencil test",
       "E6. L'effet de contour est réalisé avec le test de stencil. [3 pts]"},
      {"E7", "stencil buffer written only where needed",
       "E7. Le buffer de stencil est modifié seulement lorsque nécessaire. [1 pt]"},
      {"E9", "stencil and blending only for the fragments kept",
       "E9. Les tests de stencil et blending sont activés seulement pour le dessin des fragments "
       "conservés. [1 pt]"},
      {"E10", "Phong lighting (sun: ambient, diffuse, specular; cel bands)",
       "E10. Le modèle d'illumination de Phong est implémenté correctement. [4 pts] Vous devez "
       "implémenter le modèle d'illumination de Phong."},
      {"E11", "spotlights (cone, cutoff, exponent, attenuation)",
       "E11. Les spotlights sont implémentées correctement avec la version d'OpenGL. [1 pt]"},
      {"E12", "lighting in view space (normal matrix, light and observer vectors)",
       "E12. Les calculs sont dans le référentiel de la vue. [0.5 pt] Les calculs devront être "
       "fait dans le référentiel de la vue."},
      {"E13", "normalization after rasterization",
       "E13. Les normalisations sont effectués après la rasterisation plutôt qu'avant celle-ci. "
       "[0.5 pt]"},
      {"E14", "material properties (emission, ambient, diffuse, specular, shininess)",
       "E14. Les propriétés du matériel sont utilisées correctement. [0.5 pt]"},
      {"E15", "diffuse texture", "E15. La texture diffuse est utilisée correctement. [0.5 pt]"},
      {"E16", "lights follow their models",
       "E16. La position des lumières suit correctement le modèle correspondant. [0.5 pt]"},
      {"E17", "per-object uniforms",
       "E17. Les uniforms sont correctement envoyés au shader pour avoir des propriétés "
       "différentes par objet. [0.5 pt]"},
      {"SKY", "skybox (cubemap)", "Pour dessiner le ciel, le concept de cubemap est utilisé."},
  };
  return kCriteria;
}

const Criterion* findCriterion(const std::string& id) {
  for (const Criterion& c : criteria()) {
    if (id == c.id) return &c;
  }
  return nullptr;
}

std::vector<std::string> parseCriterionList(const std::string& text) {
  std::vector<std::string> ids;
  std::istringstream in(text);
  for (std::string id; std::getline(in, id, ',');) {
    if (id.empty()) continue;
    if (findCriterion(id) == nullptr) {
      std::string known;
      for (const Criterion& c : criteria()) known += std::string(" ") + c.id;
      throw std::invalid_argument("unknown criterion '" + id + "' (criteria:" + known + ")");
    }
    ids.push_back(id);
  }
  return ids;
}

std::vector<std::string> criteriaBrokenBy(const std::string& cause) {
  if (const auto plus = cause.find('+'); plus != std::string::npos) {
    std::vector<std::string> out = criteriaBrokenBy(cause.substr(0, plus));
    for (const std::string& id : criteriaBrokenBy(cause.substr(plus + 1))) {
      if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
    }
    return out;
  }
  // The statement's point each mistake goes against (reports::criterionOf says the same in
  // words). Stale uniforms are E17, whatever they show: the shaders use what they are sent.
  static const std::map<std::string, std::string> kBroken = {
      {"observer-world", "E12"},
      {"no-normal-matrix", "E12"},
      {"spot-direction-world", "E12"},
      {"normalized-per-vertex", "E13"},
      {"gouraud", "E10"},
      {"no-cel", "E10"},
      {"no-spot-cutoff", "E11"},
      {"opening-angle-radians", "E11"},
      {"no-attenuation", "E11"},
      {"lights-ignore-parent", "E16"},
      {"stale-material", "E17"},
      {"stale-texture", "E17"},
      {"no-texture", "E15"},
      {"glass-order", "E5"},
      {"outline", "E6"},
  };
  if (const auto it = kBroken.find(cause); it != kBroken.end()) return {it->second};
  if (cause.rfind("cel-levels-", 0) == 0) return {"E10"};
  return {};
}

}  // namespace truelight::grading
