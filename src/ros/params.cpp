#include "human_friendly_robot/ros/params.h"

#include <ros/console.h>

#include <sstream>

namespace hfr {

YAML::Node toYaml(const XmlRpc::XmlRpcValue& value)
{
  // XmlRpcValue's accessors are non-const.
  XmlRpc::XmlRpcValue& v = const_cast<XmlRpc::XmlRpcValue&>(value);
  switch (v.getType())
  {
    case XmlRpc::XmlRpcValue::TypeBoolean: return YAML::Node(static_cast<bool>(v) ? "true" : "false");
    case XmlRpc::XmlRpcValue::TypeInt: return YAML::Node(std::to_string(static_cast<int>(v)));
    case XmlRpc::XmlRpcValue::TypeDouble:
    {
      std::ostringstream s;
      s.precision(17);
      s << static_cast<double>(v);
      return YAML::Node(s.str());
    }
    case XmlRpc::XmlRpcValue::TypeString: return YAML::Node(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray:
    {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i) seq.push_back(toYaml(v[i]));
      return seq;
    }
    case XmlRpc::XmlRpcValue::TypeStruct:
    {
      YAML::Node map(YAML::NodeType::Map);
      for (auto it = v.begin(); it != v.end(); ++it) map[it->first] = toYaml(it->second);
      return map;
    }
    default: return YAML::Node();
  }
}

YAML::Node paramsAsYaml(const ros::NodeHandle& nh)
{
  XmlRpc::XmlRpcValue all;
  if (!nh.getParam(nh.getNamespace(), all)) return YAML::Node(YAML::NodeType::Map);
  return toYaml(all);
}

void loadParams(const ros::NodeHandle& nh, const std::function<void(config::YamlReader&)>& read)
{
  config::ReadErrors errors{"parameters of " + nh.getNamespace(), {}};
  config::YamlReader reader(paramsAsYaml(nh), "", errors);
  read(reader);
  if (errors.empty()) return;
  for (const std::string& e : errors.items) ROS_ERROR_STREAM(e);
  throw config::ConfigError(errors.items);
}

}  // namespace hfr
