// Bay files (README, "Bay plans"): read strictly like scenario files, sharing their blocks.
#include <string>
#include <utility>
#include <vector>

#include "io/drives_json.h"
#include "io/json_fields.h"
#include "io/scenario_sections.h"
#include "stsopt/bay.h"

namespace stsopt {
namespace {

using namespace io;  // the strict field readers

// The array `key` of `object` at `path`; required unless `required` is false (then nullptr).
bool FindArray(const Json& object, const std::string& path, const char* key, bool required,
               const Json** array, std::string* error) {
  if (!FindField(object, path, key, required, array, error)) return false;
  if (*array != nullptr && !(*array)->is_array()) {
    return Fail(error, Join(path, key) + ": expected an array, got " + (*array)->type_name());
  }
  return true;
}

bool ReadBoxes(const Json& holder, const std::string& path, bool required, bool with_row,
               std::vector<BayBox>* boxes, std::string* error) {
  const Json* array = nullptr;
  if (!FindArray(holder, path, "boxes", required, &array, error)) return false;
  if (array == nullptr) return true;
  const std::string boxes_path = Join(path, "boxes");
  for (size_t k = 0; k < array->size(); ++k) {
    const std::string box_path = Index(boxes_path, k);
    const Json& object = (*array)[k];
    BayBox box;
    const bool read = with_row ? CheckObject(object, box_path, {"mass", "height", "row"}, error)
                               : CheckObject(object, box_path, {"mass", "height"}, error);
    if (!read || !ReadNumber(object, box_path, "mass", &box.mass, error) ||
        !ReadNumber(object, box_path, "height", &box.height, error) ||
        (with_row && !ReadInteger(object, box_path, "row", &box.row, error))) {
      return false;
    }
    boxes->push_back(box);
  }
  return true;
}

bool ReadCrane(const Json& root, BayCrane* crane, std::string* error) {
  const Json* object = nullptr;
  if (!FindField(root, "", "crane", true, &object, error)) return false;
  if (object->is_object() && object->contains("payload_mass")) {
    return Fail(error, "crane.payload_mass: not in a bay file: each laden leg carries its box's "
                       "mass plus spreader.mass, each empty leg spreader.mass alone");
  }
  return CheckObject(*object, "crane", {"trolley_mass", "gravity"}, error) &&
         ReadNumber(*object, "crane", "trolley_mass", &crane->trolley_mass, error) &&
         ReadNumber(*object, "crane", "gravity", &crane->gravity, error, /*required=*/false);
}

bool ReadSpreader(const Json& root, Spreader* spreader, std::string* error) {
  const Json* object = nullptr;
  return ReadObject(root, "spreader", {"mass", "width", "height", "hoist_speed"}, true, &object,
                    error) &&
         ReadNumber(*object, "spreader", "mass", &spreader->mass, error) &&
         ReadNumber(*object, "spreader", "width", &spreader->width, error) &&
         ReadOptionalNumber(*object, "spreader", "height", &spreader->height, error) &&
         ReadOptionalNumber(*object, "spreader", "hoist_speed", &spreader->hoist_speed, error);
}

bool ReadShip(const Json& root, Ship* ship, std::string* error) {
  const Json* object = nullptr;
  const Json* rows = nullptr;
  if (!ReadObject(root, "ship", {"rows", "hold"}, true, &object, error) ||
      !FindArray(*object, "ship", "rows", true, &rows, error)) {
    return false;
  }
  for (size_t i = 0; i < rows->size(); ++i) {
    const std::string path = Index("ship.rows", i);
    const Json& entry = (*rows)[i];
    ShipRow row;
    if (!CheckObject(entry, path, {"x", "base", "width", "boxes"}, error) ||
        !ReadNumber(entry, path, "x", &row.x, error) ||
        !ReadNumber(entry, path, "base", &row.base, error) ||
        !ReadNumber(entry, path, "width", &row.width, error, /*required=*/false) ||
        !ReadBoxes(entry, path, /*required=*/true, /*with_row=*/false, &row.boxes, error)) {
      return false;
    }
    ship->rows.push_back(std::move(row));
  }
  const Json* hold = nullptr;
  if (!FindField(*object, "ship", "hold", false, &hold, error)) return false;
  if (hold == nullptr) return true;
  ShipHold cell_guides;
  if (!CheckObject(*hold, "ship.hold", {"cell_guide_top"}, error) ||
      !ReadNumber(*hold, "ship.hold", "cell_guide_top", &cell_guides.cell_guide_top, error)) {
    return false;
  }
  ship->hold = cell_guides;
  return true;
}

bool ReadLanes(const Json& root, std::vector<QuayLane>* lanes, std::string* error) {
  const Json* quay = nullptr;
  const Json* array = nullptr;
  if (!ReadObject(root, "quay", {"lanes"}, true, &quay, error) ||
      !FindArray(*quay, "quay", "lanes", true, &array, error)) {
    return false;
  }
  for (size_t j = 0; j < array->size(); ++j) {
    const std::string path = Index("quay.lanes", j);
    const Json& entry = (*array)[j];
    QuayLane lane;
    if (!CheckObject(entry, path, {"x", "surface", "width", "boxes"}, error) ||
        !ReadNumber(entry, path, "x", &lane.x, error) ||
        !ReadNumber(entry, path, "surface", &lane.surface, error) ||
        !ReadNumber(entry, path, "width", &lane.width, error, /*required=*/false) ||
        !ReadBoxes(entry, path, /*required=*/false, /*with_row=*/true, &lane.boxes, error)) {
      return false;
    }
    lanes->push_back(std::move(lane));
  }
  return true;
}

// {"row": i} or {"lane": j}.
bool ReadPlace(const Json& move, const std::string& path, const char* key, BayPlace* place,
               std::string* error) {
  const Json* object = nullptr;
  if (!FindField(move, path, key, true, &object, error)) return false;
  const std::string place_path = Join(path, key);
  if (!CheckObject(*object, place_path, {"row", "lane"}, error)) return false;
  if (object->size() != 1) {
    return Fail(error, place_path + ": expected {\"row\": index} or {\"lane\": index}");
  }
  const bool row = object->contains("row");
  place->kind = row ? BayPlace::Kind::kRow : BayPlace::Kind::kLane;
  return ReadInteger(*object, place_path, row ? "row" : "lane", &place->index, error,
                     /*required=*/true);
}

bool ReadSequence(const Json& root, BaySequence* sequence, std::string* error) {
  const Json* field = nullptr;
  if (!FindField(root, "", "sequence", true, &field, error)) return false;
  if (field->is_string()) {
    sequence->kind = field->get<std::string>();
    return true;
  }
  if (!field->is_array()) {
    return Fail(error, std::string("sequence: expected \"discharge\", \"load\" or an array of "
                                   "moves, got ") + field->type_name());
  }
  sequence->kind = kExplicitSequence;
  for (size_t i = 0; i < field->size(); ++i) {
    const std::string path = Index("sequence", i);
    const Json& entry = (*field)[i];
    BayMove move;
    if (!CheckObject(entry, path, {"from", "to"}, error) ||
        !ReadPlace(entry, path, "from", &move.from, error) ||
        !ReadPlace(entry, path, "to", &move.to, error)) {
      return false;
    }
    sequence->moves.push_back(move);
  }
  return true;
}

bool ReadBay(const Json& root, Bay* bay, std::string* error) {
  if (!CheckObject(root, "",
                   {"name", "crane", "regeneration", "drives", "rail_height", "limits",
                    "discretization", "objective", "alpha", "spreader", "ship", "obstacles",
                    "quay", "sequence"},
                   error) ||
      !ReadString(root, "", "name", &bay->name, error) || !ReadCrane(root, &bay->crane, error)) {
    return false;
  }
  // The scenario's reader of both blocks, on a scenario that lends them to the bay.
  Scenario drives_holder;
  if (!ReadRegenerationAndDrives(root, &drives_holder, error)) return false;
  bay->regeneration = drives_holder.regeneration;
  bay->drives = drives_holder.drives;
  const Json* obstacles = nullptr;
  if (!ReadNumber(root, "", "rail_height", &bay->rail_height, error) ||
      !ReadLimits(root, &bay->limits, error) ||
      !ReadDiscretization(root, &bay->discretization, error) ||
      !ReadObjective(root, &bay->objective, error) ||
      !ReadNumber(root, "", "alpha", &bay->alpha, error, /*required=*/false) ||
      !ReadSpreader(root, &bay->spreader, error) || !ReadShip(root, &bay->ship, error) ||
      !FindField(root, "", "obstacles", false, &obstacles, error) ||
      (obstacles != nullptr && !ReadStacks(root, "obstacles", &bay->obstacles, error)) ||
      !ReadLanes(root, &bay->lanes, error)) {
    return false;
  }
  return ReadSequence(root, &bay->sequence, error);
}

}  // namespace

bool ParseBay(const std::string& json_text, Bay* bay, std::string* error) {
  Json document;
  if (!ParseDocument(json_text, &document, error)) return false;
  Bay parsed;  // the defaults, which the optional fields keep
  if (!ReadBay(document, &parsed, error) || !BayIsValid(parsed, error)) return false;
  *bay = std::move(parsed);
  return true;
}

bool LoadBay(const std::string& path, Bay* bay, std::string* error, std::string* source) {
  std::string text;
  if (!ReadTextFile(path, "bay file", &text, error)) return false;
  std::string parse_error;
  if (!ParseBay(text, bay, &parse_error)) return Fail(error, path + ": " + parse_error);
  if (source != nullptr) *source = std::move(text);
  return true;
}

}  // namespace stsopt
