#include "coactive_ros/ros_params.h"

#include <cmath>

namespace coactive {
namespace ros_params {

using XmlRpc::XmlRpcValue;

Status badParam(const ros::NodeHandle& nh, const std::string& key, const std::string& why) {
  return Status::error(StatusCode::kInvalidArgument, "parameter " + nh.resolveName(key) + ": " + why);
}

bool isNumber(const XmlRpcValue& v) {
  return v.getType() == XmlRpcValue::TypeDouble || v.getType() == XmlRpcValue::TypeInt;
}

double toDouble(XmlRpcValue& v) {
  return v.getType() == XmlRpcValue::TypeInt ? static_cast<double>(static_cast<int>(v)) : static_cast<double>(v);
}

Status readDouble(const ros::NodeHandle& nh, const std::string& key, double min, double max, double* out) {
  XmlRpcValue v;
  if (!nh.getParam(key, v)) return Status::success();
  if (!isNumber(v)) return badParam(nh, key, "must be a number");
  const double value = toDouble(v);
  if (!std::isfinite(value) || value < min || value > max) {
    return badParam(nh, key,
                    std::to_string(value) + " is outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  *out = value;
  return Status::success();
}

Status readPositiveDouble(const ros::NodeHandle& nh, const std::string& key, double* out) {
  XmlRpcValue v;
  if (!nh.getParam(key, v)) return Status::success();
  if (!isNumber(v)) return badParam(nh, key, "must be a number");
  const double value = toDouble(v);
  if (!std::isfinite(value) || value <= 0.0) return badParam(nh, key, "must be finite and positive");
  *out = value;
  return Status::success();
}

Status readInt(const ros::NodeHandle& nh, const std::string& key, int min, int max, int* out) {
  XmlRpcValue v;
  if (!nh.getParam(key, v)) return Status::success();
  if (v.getType() != XmlRpcValue::TypeInt) return badParam(nh, key, "must be an integer");
  const int value = static_cast<int>(v);
  if (value < min || value > max) {
    return badParam(nh, key,
                    std::to_string(value) + " is outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  *out = value;
  return Status::success();
}

Status readBool(const ros::NodeHandle& nh, const std::string& key, bool* out) {
  XmlRpcValue v;
  if (!nh.getParam(key, v)) return Status::success();
  if (v.getType() != XmlRpcValue::TypeBoolean) return badParam(nh, key, "must be true or false");
  *out = static_cast<bool>(v);
  return Status::success();
}

Status readString(const ros::NodeHandle& nh, const std::string& key, std::string* out) {
  XmlRpcValue v;
  if (!nh.getParam(key, v)) return Status::success();
  if (v.getType() != XmlRpcValue::TypeString) return badParam(nh, key, "must be a string");
  *out = static_cast<std::string>(v);
  return Status::success();
}

Status readRequiredString(const ros::NodeHandle& nh, const std::string& key, std::string* out) {
  XmlRpcValue v;
  if (!nh.getParam(key, v)) return badParam(nh, key, "is required but not set");
  if (v.getType() != XmlRpcValue::TypeString || static_cast<std::string>(v).empty()) {
    return badParam(nh, key, "must be a non-empty string");
  }
  *out = static_cast<std::string>(v);
  return Status::success();
}

Status readNumberMap(const ros::NodeHandle& nh, const std::string& key, std::map<std::string, double>* out) {
  XmlRpcValue v;
  if (!nh.getParam(key, v)) return Status::success();
  if (v.getType() != XmlRpcValue::TypeStruct) return badParam(nh, key, "must be a dictionary {name: number}");
  for (auto& [name, value] : v) {
    if (!isNumber(value)) return badParam(nh, key + "/" + name, "must be a number");
    const double number = toDouble(value);
    if (!std::isfinite(number)) return badParam(nh, key + "/" + name, "must be finite");
    (*out)[name] = number;
  }
  return Status::success();
}

Status readStringMap(const ros::NodeHandle& nh, const std::string& key, std::map<std::string, std::string>* out) {
  XmlRpcValue v;
  if (!nh.getParam(key, v)) return Status::success();
  if (v.getType() != XmlRpcValue::TypeStruct) return badParam(nh, key, "must be a dictionary {name: string}");
  for (auto& [name, value] : v) {
    if (value.getType() != XmlRpcValue::TypeString || static_cast<std::string>(value).empty()) {
      return badParam(nh, key + "/" + name, "must be a non-empty string");
    }
    (*out)[name] = static_cast<std::string>(value);
  }
  return Status::success();
}

Status readNumberList(const ros::NodeHandle& nh, const std::string& key, std::vector<double>* out) {
  XmlRpcValue v;
  if (!nh.getParam(key, v)) return Status::success();
  if (v.getType() != XmlRpcValue::TypeArray) return badParam(nh, key, "must be a list of numbers");
  for (int i = 0; i < v.size(); ++i) {
    if (!isNumber(v[i]) || !std::isfinite(toDouble(v[i]))) {
      return badParam(nh, key, "entry " + std::to_string(i) + " is not a finite number");
    }
    out->push_back(toDouble(v[i]));
  }
  return Status::success();
}

}  // namespace ros_params
}  // namespace coactive
