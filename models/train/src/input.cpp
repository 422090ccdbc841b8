#include "models/train/input.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "models/train/car_fields.hpp"
#include "models/train/declarations.hpp"
#include "sweep/error.hpp"
#include "sweep/input_declarations.hpp"
#include "sweep/parameter_builder.hpp"

// Every range, default and choice list is the declaration's (declarations.cpp, the car fields from
// car_fields.cpp): this file states only the rules between fields.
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

// IM names a car of this consist: the message says where its upper bound comes from (the lower one
// is the declared minimum, 2: car 1 moves).
int read_impacted_car(const InputView& root, int cars) {
    const double lowest = *root.declaration("impacted_car").minimum;
    const std::string expected = "an integer in [" + format_number(lowest) + ", N], N = " + std::to_string(cars) + " cars in the consist";
    if (!root.has("impacted_car")) root.fail("impacted_car", "missing required field (expected " + expected + ")");
    const auto& raw = root.json().at("impacted_car");
    const double im = raw.is_number() ? raw.get<double>() : lowest;  // not a number: integer() says so below
    if (std::floor(im) == im && !(im >= lowest && im <= cars)) {
        root.fail("impacted_car", "value " + format_number(im) + " out of range for \"impacted_car\" (expected " + expected + ")");
    }
    return static_cast<int>(root.integer("impacted_car"));  // its type (the bounds held above)
}

// PRMT(2) > PRMT(1): the bound is another field, so the message names both.
double read_t_end(const InputView& integration, double t_start_s) {
    const double t_end_s = integration.number("t_end_s");
    if (!(t_end_s > t_start_s)) {
        integration.fail("t_end_s", "value " + format_number(t_end_s) +
                                        " out of range for \"integration.t_end_s\" (expected a number > "
                                        "integration.t_start_s = " + format_number(t_start_s) + " s)");
    }
    return t_end_s;
}

// A car type may carry a free-text description besides the consist entry's car fields.
std::vector<std::string_view> car_type_keys() {
    std::vector<std::string_view> keys;
    keys.push_back("description");
    for (const auto& f : car_fields()) keys.push_back(f.key);
    return keys;
}

// Reads one field of car `index` (1-based) from the override object, else from the car type,
// else the declared default. Errors name the car: "car 6 (box-empty): value -1 out of range (...)".
// Both views read through the declaration of consist[].<key>.
double read_field(const CarField& field, int index, const std::string& type_name,
                  const InputView* overrides, const InputView* type) {
    const std::string who = car_label(index, type_name);
    const InputView* source = nullptr;
    if (overrides && overrides->has(field.key)) source = overrides;
    else if (type && type->has(field.key)) source = type;
    if (!source) {
        const InputView& where = overrides ? *overrides : *type;
        const ParameterDecl& decl = where.declaration(field.key);
        if (!decl.default_value.is_null()) return where.number(field.key);
        throw InputError(where.pointer_to(field.key), who + ": missing required field " + in_quotes(field.key) + " (expected a number " +
                                                          declare::range_of(decl).describe() + ", " + decl.unit + ")");
    }
    try {
        return source->number(field.key);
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
        if (type_name.empty()) throw InputError(entry.pointer(), "expected a car type name or a car object, got an empty string");
    } else if (entry.json().is_object()) {
        overrides = entry;
        entry.only();
        type_name = entry.string("type");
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
        type = car_types.object(type_name).declared_like(entry);  // car_types is open: its cars read as consist entries
        type->only(car_type_keys());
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

Problem parse_problem(const nlohmann::json& input) { return parse_problem(declarations_of<declared_parameters>().view(input)); }

Problem parse_problem(const InputView& root) {
    root.only();
    Problem problem;

    const InputView options = root.object("options");  // declared {} by default
    options.only();
    const auto dof = options.choice("degrees_of_freedom");
    problem.dof = static_cast<DegreesOfFreedom>(std::find(dof_choices().begin(), dof_choices().end(), dof) - dof_choices().begin() + 1);
    problem.truck_friction = options.choice("truck_friction") == "viscous" ? TruckFriction::viscous : TruckFriction::coulomb;
    problem.impacted_end_coupled = options.boolean("impacted_end_coupled");

    const InputView car_types = root.object("car_types");  // declared {} by default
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

    problem.impact_speed_mph = root.number("impact_speed_mph");
    problem.impacted_car = read_impacted_car(root, n);

    const InputView integ = root.object("integration");  // declared {} by default
    integ.only();
    auto& c = problem.integration;
    c.t_start_s = integ.number("t_start_s");
    c.t_end_s = read_t_end(integ, c.t_start_s);
    c.step_s = integ.number("step_s");
    c.accuracy = integ.number("accuracy");
    c.print_step_s = integ.number("print_step_s");
    return problem;
}

}  // namespace sweep::models::train
