#pragma once
// Typed, range-checked reading of node parameters, shared by the coactive nodes (coactive_ros).
// Each reader leaves *out unchanged when the key is absent (readRequiredString excepted) and returns
// kInvalidArgument naming the resolved key and what is wrong with its value.

#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <map>
#include <string>
#include <vector>

#include "coactive_core/status.h"

namespace coactive {
namespace ros_params {

/// kInvalidArgument "parameter <resolved key>: <why>".
Status badParam(const ros::NodeHandle& nh, const std::string& key, const std::string& why);
/// An XML-RPC int or double.
bool isNumber(const XmlRpc::XmlRpcValue& v);
/// The value of an XML-RPC int or double (isNumber must hold).
double toDouble(XmlRpc::XmlRpcValue& v);

/// A finite number in [min, max].
Status readDouble(const ros::NodeHandle& nh, const std::string& key, double min, double max, double* out);
/// A finite number > 0.
Status readPositiveDouble(const ros::NodeHandle& nh, const std::string& key, double* out);
/// An integer in [min, max].
Status readInt(const ros::NodeHandle& nh, const std::string& key, int min, int max, int* out);
Status readBool(const ros::NodeHandle& nh, const std::string& key, bool* out);
Status readString(const ros::NodeHandle& nh, const std::string& key, std::string* out);
/// A non-empty string; a missing key is an error too.
Status readRequiredString(const ros::NodeHandle& nh, const std::string& key, std::string* out);
/// A dictionary {name: finite number}, e.g. joint positions {joint: position}; entries are added to *out.
Status readNumberMap(const ros::NodeHandle& nh, const std::string& key, std::map<std::string, double>* out);
/// A dictionary {name: non-empty string}, e.g. a robot config's arm_links; entries are added to *out.
Status readStringMap(const ros::NodeHandle& nh, const std::string& key, std::map<std::string, std::string>* out);
/// A list of finite numbers; entries are appended to *out.
Status readNumberList(const ros::NodeHandle& nh, const std::string& key, std::vector<double>* out);

}  // namespace ros_params
}  // namespace coactive
