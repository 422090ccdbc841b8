#include "models/train/input.hpp"

#include <algorithm>
#include <string>

#include "models/train/car_fields.hpp"
#include "sweep/error.hpp"
#include "sweep/input.hpp"

namespace sweep::models::train {
namespace {

std::string in_quotes(std::string_view s) {
    std::string out;
    out.reserve(s.size() + 2);
    out += '"';
    out += s;
    out += '"';
    return out;
}

// "car 3 (box)": how errors name a car.
std::string car_label(int index, const std::string& type) {
    std::string s = "car ";
    s += std::to_string(index);
    if (!type.empty()) {
        s += " (";
        s += type;
        s += ')';
    }
    return s;
}

Range at_least(double min) {
    Range r;
    r.min = min;
    return r;
}
Range above(double min) {
    Range r;
    r.min = min;
    r.min_exclusive = true;
    return r;
}
// IM names a car of this consist: the message says where its upper bound comes from.
int read_impacted_car(const InputView& root, int cars) {
    const std::string expected = "an integer in [2, N], N = " + std::to_string(cars) + " cars in the consist";
    if (!root.has("impacted_car")) root.fail("impacted_car", "missing required field (expected " + expected + ")");
    const long long im = root.integer("impacted_car");
    if (im < 2 || im > cars) {
        root.fail("impacted_car", "value " + std::to_string(im) + " out of range for \"impacted_car\" (expected " +
                                      expected + ")");
    }
    return static_cast<int>(im);
}

// PRMT(2) > PRMT(1): the bound is another field, so the message names both.
double read_t_end(const InputView& integration, double t_start_s, double fallback) {
    const double t_end_s = integration.number_or("t_end_s", fallback);
    if (!(t_end_s > t_start_s)) {
        integration.fail("t_end_s", "value " + format_number(t_end_s) +
                                        " out of range for \"integration.t_end_s\" (expected a number > "
                                        "integration.t_start_s = " + format_number(t_start_s) + " s)");
    }
    return t_end_s;
}

// A consist entry may name its type; a car type may carry a free-text description.
std::vector<std::string_view> car_keys(bool consist_entry) {
    std::vector<std::string_view> keys;
    keys.push_back(consist_entry ? "type" : "description");
    for (const auto& f : car_fields()) keys.push_back(f.key);
    return keys;
}

// Reads one field of car `index` (1-based) from the override object, else from the car type,
// else the default. Errors name the car: "car 6 (box-empty): value -1 out of range (...)".
double read_field(const CarField& field, int index, const std::string& type_name,
                  const InputView* overrides, const InputView* type) {
    const std::string who = car_label(index, type_name);
    const InputView* source = nullptr;
    if (overrides && overrides->has(field.key)) source = overrides;
    else if (type && type->has(field.key)) source = type;
    if (!source) {
        if (field.fallback) return *field.fallback;
        const InputView& where = overrides ? *overrides : *type;
        throw InputError(where.pointer_to(field.key),
                         who + ": missing required field " + in_quotes(field.key) + " (expected a number " +
                             field.range.describe() + ", " + std::string(field.unit) + ")");
    }
    try {
        return source->number(field.key, field.range);
    } catch (const InputError& e) {
        throw InputError(e.pointer(), who + ": " + e.message());
    }
}

Car read_car(int index, const InputView& entry, const InputView& car_types, TruckFriction friction) {
    std::string type_name;
    std::optional<InputView> overrides;
    std::optional<InputView> type;
    if (entry.json().is_string()) {
        type_name = entry.json().get<std::string>();
    } else if (entry.json().is_object()) {
        overrides = entry;
        entry.only(car_keys(true));
        type_name = entry.string_or("type", "");
    } else {
        throw InputError(entry.pointer(), "expected a car type name or a car object, got " +
                                              json_type_name(entry.json()));
    }
    if (!type_name.empty()) {
        if (!car_types.has(type_name)) {
            std::vector<std::string> names;
            for (const auto& [name, unused] : car_types.json().items()) names.push_back(name);
            std::string message = "unknown car type " + in_quotes(type_name);
            if (auto guess = did_you_mean(type_name, names)) message += " (did you mean " + in_quotes(*guess) + "?)";
            else if (!names.empty()) message += " (not in /car_types)";
            throw InputError(overrides ? entry.pointer_to("type") : entry.pointer(), message);
        }
        type = car_types.object(type_name);
        type->only(car_keys(false));
    }
    Car car;
    car.type = type_name;
    const auto& tf = truck_friction_field(friction);
    for (const auto& field : car_fields()) {
        if (field.fortran == "TF" && field.key != tf.key) continue;
        car.*field.member = read_field(field, index, type_name, overrides ? &*overrides : nullptr,
                                       type ? &*type : nullptr);
    }
    return car;
}

}  // namespace

const std::vector<std::string>& dof_choices() {
    static const std::vector<std::string> choices = {"body", "lading", "trucks", "lading_and_trucks"};
    return choices;
}

const std::vector<std::string>& truck_friction_choices() {
    static const std::vector<std::string> choices = {"coulomb", "viscous"};
    return choices;
}

Problem parse_problem(const nlohmann::json& input) {
    const InputView root(input, "");
    root.only({"car_types", "consist", "impact_speed_mph", "impacted_car", "options", "integration"});
    Problem problem;

    if (auto options = root.optional_object("options")) {
        options->only({"degrees_of_freedom", "truck_friction", "impacted_end_coupled"});
        if (options->has("degrees_of_freedom")) {
            const auto s = options->choice("degrees_of_freedom", dof_choices());
            const auto at = std::find(dof_choices().begin(), dof_choices().end(), s) - dof_choices().begin();
            problem.dof = static_cast<DegreesOfFreedom>(at + 1);
        }
        if (options->has("truck_friction")) {
            problem.truck_friction = options->choice("truck_friction", truck_friction_choices()) == "viscous"
                                         ? TruckFriction::viscous
                                         : TruckFriction::coulomb;
        }
        problem.impacted_end_coupled = options->boolean_or("impacted_end_coupled", false);
    }

    const nlohmann::json empty = nlohmann::json::object();
    const InputView car_types = root.has("car_types") ? root.object("car_types") : InputView(empty, "/car_types");
    const auto consist = root.array("consist", 2);
    for (std::size_t i = 0; i < consist.size(); ++i) {
        problem.cars.push_back(read_car(static_cast<int>(i + 1), consist[i], car_types, problem.truck_friction));
    }
    const int n = static_cast<int>(problem.cars.size());
    for (int i = 0; i < n; ++i) {
        const Car& car = problem.cars[i];
        if (has_trucks(problem.dof) && !(car.truck_weight_kips > 0.0)) {
            const std::string who = car_label(i + 1, car.type);
            throw InputError(consist[i].json().is_object() && consist[i].has("truck_weight_kips")
                                 ? consist[i].pointer_to("truck_weight_kips")
                                 : consist[i].pointer(),
                             who + ": truck_weight_kips must be > 0 with degrees_of_freedom " +
                                 in_quotes(dof_choices()[static_cast<int>(problem.dof) - 1]) +
                                 " (the truck equation divides by it)");
        }
    }

    problem.impact_speed_mph = root.number("impact_speed_mph", at_least(0.0));
    problem.impacted_car = read_impacted_car(root, n);

    if (auto integ = root.optional_object("integration")) {
        integ->only({"t_start_s", "t_end_s", "step_s", "accuracy", "print_step_s"});
        auto& c = problem.integration;
        c.t_start_s = integ->number_or("t_start_s", c.t_start_s);
        c.t_end_s = read_t_end(*integ, c.t_start_s, c.t_end_s);
        c.step_s = integ->number_or("step_s", c.step_s, above(0.0));
        c.accuracy = integ->number_or("accuracy", c.accuracy, above(0.0));
        c.print_step_s = integ->number_or("print_step_s", c.print_step_s, above(0.0));
    }
    return problem;
}

}  // namespace sweep::models::train
