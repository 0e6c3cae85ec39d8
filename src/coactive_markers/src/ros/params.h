#pragma once
// Typed, range-checked reading of private parameters for the coactive_markers nodes (package-internal glue).
// Each reader leaves *out unchanged when the key is absent and names the key when its value is wrong.

#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <string>

#include "coactive_planner/status.h"

namespace coactive {
namespace markers {
namespace params {

Status badParam(const ros::NodeHandle& nh, const std::string& key, const std::string& why);
bool isNumber(const XmlRpc::XmlRpcValue& v);
double toDouble(XmlRpc::XmlRpcValue& v);
Status readDouble(const ros::NodeHandle& nh, const std::string& key, double min, double max, double* out);
Status readInt(const ros::NodeHandle& nh, const std::string& key, int min, int max, int* out);
Status readBool(const ros::NodeHandle& nh, const std::string& key, bool* out);
Status readString(const ros::NodeHandle& nh, const std::string& key, std::string* out);

}  // namespace params
}  // namespace markers
}  // namespace coactive
