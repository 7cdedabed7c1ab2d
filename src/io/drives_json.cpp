#include "io/drives_json.h"

#include <utility>

namespace stsopt::io {
namespace {

// The sub-object `key` of `object` at `path`, checked for unknown fields; nullptr if absent.
bool ReadSubObject(const Json& object, const std::string& path, const char* key, Fields fields,
                   const Json** sub, std::string* error) {
  return FindField(object, path, key, false, sub, error) &&
         (*sub == nullptr || CheckObject(**sub, Join(path, key), fields, error));
}

// drives.<name>; *regeneration is set when the file gives regeneration_efficiency.
bool ReadDriveTrain(const Json& drives, const char* name, DriveTrain* train,
                    std::optional<double>* regeneration, std::string* error) {
  const std::string path = Join("drives", name);
  const Json* object = nullptr;
  if (!ReadSubObject(drives, "drives", name,
                     {"motoring_efficiency", "regeneration_efficiency", "copper_loss", "friction",
                      "inertia"},
                     &object, error))
    return false;
  if (object == nullptr) return true;
  double efficiency = 0.0;
  const Json* given = nullptr;
  if (!FindField(*object, path, "regeneration_efficiency", false, &given, error)) return false;
  if (given != nullptr) {
    if (!ToNumber(*given, Join(path, "regeneration_efficiency"), &efficiency, error)) return false;
    *regeneration = efficiency;
  }
  const Json* friction = nullptr;
  if (!ReadNumber(*object, path, "motoring_efficiency", &train->motoring_efficiency, error,
                  false) ||
      !ReadNumber(*object, path, "copper_loss", &train->copper_loss, error, false) ||
      !ReadNumber(*object, path, "inertia", &train->inertia, error, false) ||
      !ReadSubObject(*object, path, "friction", {"coulomb", "viscous", "smoothing_speed"},
                     &friction, error))
    return false;
  if (friction == nullptr) return true;
  const std::string friction_path = Join(path, "friction");
  return ReadNumber(*friction, friction_path, "coulomb", &train->friction.coulomb, error, false) &&
         ReadNumber(*friction, friction_path, "viscous", &train->friction.viscous, error, false) &&
         ReadNumber(*friction, friction_path, "smoothing_speed", &train->friction.smoothing_speed,
                    error, false);
}

// drives.storage: capacity, power, efficiency and initial_charge required, final_charge not.
bool ReadStorage(const Json& drives, std::optional<DcBusStorage>* storage, std::string* error) {
  const Json* object = nullptr;
  if (!ReadSubObject(drives, "drives", "storage",
                     {"capacity", "power", "efficiency", "initial_charge", "final_charge"},
                     &object, error))
    return false;
  if (object == nullptr) return true;
  const std::string path = "drives.storage";
  DcBusStorage store;
  double final_charge = 0.0;
  const Json* final_given = nullptr;
  if (!ReadNumber(*object, path, "capacity", &store.capacity, error) ||
      !ReadNumber(*object, path, "power", &store.power, error) ||
      !ReadNumber(*object, path, "efficiency", &store.efficiency, error) ||
      !ReadNumber(*object, path, "initial_charge", &store.initial_charge, error) ||
      !FindField(*object, path, "final_charge", false, &final_given, error))
    return false;
  if (final_given != nullptr) {
    if (!ToNumber(*final_given, Join(path, "final_charge"), &final_charge, error)) return false;
    store.final_charge = final_charge;
  }
  *storage = store;
  return true;
}

}  // namespace

bool ReadRegenerationAndDrives(const Json& root, Scenario* scenario, std::string* error) {
  const Json* regeneration = nullptr;
  Regeneration& gamma = scenario->regeneration;
  if (!ReadObject(root, "regeneration", {"trolley", "hoist"}, false, &regeneration, error))
    return false;
  if (regeneration != nullptr &&
      (!ReadNumber(*regeneration, "regeneration", "trolley", &gamma.trolley, error, false) ||
       !ReadNumber(*regeneration, "regeneration", "hoist", &gamma.hoist, error, false)))
    return false;

  const Json* drives = nullptr;
  Drives& model = scenario->drives;
  if (!ReadObject(root, "drives",
                  {"speed_loop_bandwidth", "trolley", "hoist", "auxiliary_power", "storage"}, false,
                  &drives,
                  error))
    return false;
  if (drives == nullptr) return true;
  if (!ReadNumber(*drives, "drives", "speed_loop_bandwidth", &model.speed_loop_bandwidth, error,
                  false) ||
      !ReadNumber(*drives, "drives", "auxiliary_power", &model.auxiliary_power, error, false) ||
      !ReadStorage(*drives, &model.storage, error))
    return false;
  const std::pair<const char*, double*> names[] = {{"trolley", &gamma.trolley},
                                                   {"hoist", &gamma.hoist}};
  for (const auto& [name, short_form] : names) {
    std::optional<double> long_form;
    DriveTrain& train = std::string(name) == "trolley" ? model.trolley : model.hoist;
    if (!ReadDriveTrain(*drives, name, &train, &long_form, error)) return false;
    if (!long_form.has_value()) continue;
    if (regeneration != nullptr && regeneration->contains(name)) {
      return Fail(error, std::string("drives.") + name +
                             ".regeneration_efficiency: regeneration." + name +
                             " gives it too (its short form); give one of the two");
    }
    *short_form = *long_form;
  }
  return true;
}

nlohmann::ordered_json DrivesToJson(const Drives& drives) {
  using Ordered = nlohmann::ordered_json;
  Ordered json = {{"speed_loop_bandwidth", drives.speed_loop_bandwidth}};
  const DriveTrain neutral;
  const std::pair<const char*, const DriveTrain*> trains[] = {{"trolley", &drives.trolley},
                                                              {"hoist", &drives.hoist}};
  for (const auto& [name, train] : trains) {
    if (train->motoring_efficiency == neutral.motoring_efficiency && train->Lossless() &&
        train->friction.smoothing_speed == neutral.friction.smoothing_speed)
      continue;
    // The regeneration efficiency stays in `regeneration`, the short form.
    json[name] = {{"motoring_efficiency", train->motoring_efficiency},
                  {"copper_loss", train->copper_loss},
                  {"friction",
                   {{"coulomb", train->friction.coulomb},
                    {"viscous", train->friction.viscous},
                    {"smoothing_speed", train->friction.smoothing_speed}}},
                  {"inertia", train->inertia}};
  }
  if (drives.auxiliary_power != 0.0) json["auxiliary_power"] = drives.auxiliary_power;
  if (drives.storage) {
    const DcBusStorage& store = *drives.storage;
    json["storage"] = {{"capacity", store.capacity},
                       {"power", store.power},
                       {"efficiency", store.efficiency},
                       {"initial_charge", store.initial_charge}};
    if (store.final_charge) json["storage"]["final_charge"] = *store.final_charge;
  }
  return json;
}

}  // namespace stsopt::io
