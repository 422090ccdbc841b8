// Attributes: the units, roles and provenance every results file carries.
#include "h5.hpp"

#include <algorithm>
#include <optional>

namespace sweep::h5 {

void write_attr(hid_t object, const std::string& name, const std::string& value) {
    Handle type = string_type();
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    Handle attr(H5Acreate2(object, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                "creating attribute " + name);
    const char* text = value.c_str();
    check(H5Awrite(attr.id(), type.id(), &text), "writing attribute " + name);
}

void write_attr(hid_t object, const std::string& name, double value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    Handle attr(H5Acreate2(object, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                "creating attribute " + name);
    check(H5Awrite(attr.id(), H5T_NATIVE_DOUBLE, &value), "writing attribute " + name);
}

void write_attr(hid_t object, const std::string& name, std::int64_t value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    Handle attr(H5Acreate2(object, name.c_str(), H5T_NATIVE_INT64, space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                "creating attribute " + name);
    check(H5Awrite(attr.id(), H5T_NATIVE_INT64, &value), "writing attribute " + name);
}

std::string read_attr_string(hid_t object, const std::string& name) {
    if (H5Aexists(object, name.c_str()) <= 0) return "";
    Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, "opening attribute " + name);
    Handle file_type(H5Aget_type(attr.id()), H5Tclose, "attribute type");
    if (H5Tget_class(file_type.id()) != H5T_STRING) return "";
    if (H5Tis_variable_str(file_type.id()) > 0) {
        Handle type = string_type();
        char* text = nullptr;
        check(H5Aread(attr.id(), type.id(), &text), "reading attribute " + name);
        std::string value = text ? text : "";
        H5free_memory(text);
        return value;
    }
    const std::size_t size = H5Tget_size(file_type.id());
    std::string value(size, '\0');
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    H5Tset_size(type.id(), size);
    check(H5Aread(attr.id(), type.id(), value.data()), "reading attribute " + name);
    value.erase(std::find(value.begin(), value.end(), '\0'), value.end());
    return value;
}

std::optional<double> read_attr_number(hid_t object, const std::string& name) {
    if (H5Aexists(object, name.c_str()) <= 0) return std::nullopt;
    Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, "opening attribute " + name);
    Handle file_type(H5Aget_type(attr.id()), H5Tclose, "attribute type");
    const auto cls = H5Tget_class(file_type.id());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) return std::nullopt;
    double value = 0;
    check(H5Aread(attr.id(), H5T_NATIVE_DOUBLE, &value), "reading attribute " + name);
    return value;
}

}  // namespace sweep::h5
