#pragma once
// Services whose requests are checked before they are decoded. roscpp decodes a request into its message type before
// the callback runs, and an array's length field is trusted: a 1 KB request claiming 2^28 float64 values makes the
// node allocate and zero 2 GB first. advertiseBoundedService() puts a helper in front of the typed callback that
//   1. refuses a request of more than `max_request_bytes` bytes (REQUEST_TOO_LARGE),
//   2. decodes it with BoundedIStream, which checks every array's claimed length against the bytes actually left in
//      the request before it allocates anything (a claim the bytes cannot hold is REQUEST_TOO_LARGE naming it), and
//   3. hands the decoded request to the callback as usual.
// A refused request gets a response with only its `status` filled (every coactive service response has one), so a
// client sees why; roscpp itself reads the raw request into memory first (up to its own 1 GB limit), which this
// cannot avoid, and that memory is given back to the system after a large refusal (malloc_trim).
// Threading: as roscpp's own helper; the callback runs on whichever spinner thread serves the call.

#include <ros/ros.h>
#include <ros/serialization.h>
#include <ros/service_callback_helper.h>

#include <boost/make_shared.hpp>
#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "coactive_core/status.h"

namespace coactive {
namespace bounded {

/// An array whose claimed length the remaining request bytes cannot hold.
class OversizedArray : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The smallest serialised size of a T (a default-constructed one: every array and string empty).
template <typename T>
std::uint32_t minimumSize() {
  static const std::uint32_t size = [] {
    const std::uint32_t length = ros::serialization::serializationLength(T());
    return length > 0 ? length : 1u;
  }();
  return size;
}

/// ros::serialization::IStream that refuses an array length the rest of the buffer cannot hold, before resizing.
class BoundedIStream : public ros::serialization::Stream {
 public:
  static const ros::serialization::StreamType stream_type = ros::serialization::stream_types::Input;

  BoundedIStream(std::uint8_t* data, std::uint32_t count) : ros::serialization::Stream(data, count) {}

  template <typename T>
  void next(T& value) {
    ros::serialization::deserialize(*this, value);
  }

  template <typename T, typename Allocator>
  void next(std::vector<T, Allocator>& values) {
    std::uint32_t length = 0;
    next(length);
    const std::uint32_t least = minimumSize<T>();
    if (length > getLength() / least) {
      throw OversizedArray("an array claims " + std::to_string(length) + " elements of at least " +
                           std::to_string(least) + " bytes, but only " + std::to_string(getLength()) +
                           " bytes of the request follow");
    }
    values.resize(length);
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      if (length > 0) std::memcpy(values.data(), advance(length * sizeof(T)), length * sizeof(T));
    } else {
      for (T& value : values) next(value);
    }
  }

  template <typename T>
  BoundedIStream& operator>>(T& value) {
    next(value);
    return *this;
  }
};

/// Returns memory freed after refusing a large request to the system.
void releaseMemory();
/// The status of a refused request.
Status refusal(StatusCode code, const std::string& service, const std::string& why);

/// roscpp's ServiceCallbackHelper with the checks above in front of `callback`.
template <typename Service>
class BoundedServiceHelper : public ros::ServiceCallbackHelper {
 public:
  using Request = typename Service::Request;
  using Response = typename Service::Response;
  using Callback = std::function<bool(Request&, Response&)>;

  BoundedServiceHelper(std::string service, std::size_t max_request_bytes, Callback callback)
      : service_(std::move(service)), max_request_bytes_(max_request_bytes), callback_(std::move(callback)) {}

  bool call(ros::ServiceCallbackHelperCallParams& params) override {
    ros::SerializedMessage& raw = params.request;
    const std::size_t bytes = raw.num_bytes - static_cast<std::size_t>(raw.message_start - raw.buf.get());
    if (bytes > max_request_bytes_) {
      raw = ros::SerializedMessage();
      releaseMemory();
      return refuse(
          params, StatusCode::kRequestTooLarge,
          "the request has " + std::to_string(bytes) + " bytes, the cap is " + std::to_string(max_request_bytes_));
    }
    Request request;
    try {
      BoundedIStream stream(raw.message_start, static_cast<std::uint32_t>(bytes));
      ros::serialization::deserialize(stream, request);
    } catch (const OversizedArray& error) {
      return refuse(params, StatusCode::kRequestTooLarge, error.what());
    } catch (const ros::serialization::StreamOverrunException&) {
      return refuse(params, StatusCode::kInvalidArgument, "the request ends in the middle of a field");
    } catch (const std::bad_alloc&) {
      releaseMemory();
      return refuse(params, StatusCode::kRequestTooLarge, "the request does not fit in memory");
    }
    Response response;
    const bool ok = callback_(request, response);
    params.response = ros::serialization::serializeServiceResponse(ok, response);
    return ok;
  }

 private:
  bool refuse(ros::ServiceCallbackHelperCallParams& params, StatusCode code, const std::string& why) {
    const Status status = refusal(code, service_, why);
    Response response;
    response.status.code = static_cast<std::uint8_t>(status.code);
    response.status.message = status.message;
    params.response = ros::serialization::serializeServiceResponse(true, response);
    return true;
  }

  std::string service_;
  std::size_t max_request_bytes_;
  Callback callback_;
};

}  // namespace bounded

/// nh.advertiseService(name, ...) with the request checked before it is decoded (see above). `object`'s
/// `method` is the usual typed callback.
template <typename Service, typename Object>
ros::ServiceServer advertiseBoundedService(ros::NodeHandle& nh, const std::string& name, std::size_t max_request_bytes,
                                           bool (Object::*method)(typename Service::Request&,
                                                                  typename Service::Response&),
                                           Object* object) {
  ros::AdvertiseServiceOptions options;
  options.service = name;
  options.md5sum = ros::service_traits::md5sum<Service>();
  options.datatype = ros::service_traits::datatype<Service>();
  options.req_datatype = ros::message_traits::datatype<typename Service::Request>();
  options.res_datatype = ros::message_traits::datatype<typename Service::Response>();
  options.helper = boost::make_shared<bounded::BoundedServiceHelper<Service>>(
      nh.resolveName(name), max_request_bytes,
      [object, method](typename Service::Request& request, typename Service::Response& response) {
        return (object->*method)(request, response);
      });
  return nh.advertiseService(options);
}

}  // namespace coactive
