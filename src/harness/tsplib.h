// Reading TSPLIB95 problem files (EUC_2D node coordinates, EXPLICIT FULL_MATRIX weights) and
// tables of best known tour lengths (`name : length` lines) for the TSP benchmark.
#pragma once

#include <Eigen/Core>
#include <istream>
#include <map>
#include <string>
#include <vector>

#include "global/tsp.h"

namespace asip {

/// One TSPLIB problem as read from its file.
struct TsplibProblem {
  std::string name;                     ///< NAME field (the file stem if absent)
  std::string type;                     ///< "TSP" or "ATSP"
  int dimension = 0;                    ///< number of nodes
  std::string edge_weight_type;         ///< "EUC_2D" or "EXPLICIT"
  std::vector<Eigen::Vector2d> coords;  ///< EUC_2D: node i at coords[i] (file ids are 1-based)
  std::vector<double> weights;          ///< EXPLICIT: FULL_MATRIX, row-major, n * n

  /// The solver's view: EUC_2D with TSPLIB's nint rounding, or the explicit matrix.
  TspInstance ToInstance() const;
};

/// Reads a TSPLIB file. @throws std::runtime_error "PATH:LINE: what is wrong" for unreadable
/// files, unsupported kinds (other TYPE, EDGE_WEIGHT_TYPE or EDGE_WEIGHT_FORMAT) and bad data.
TsplibProblem ReadTsplib(const std::string& path);

/// The same from a stream; `source` names it in error messages.
TsplibProblem ParseTsplib(std::istream& in, const std::string& source);

/// Reads `name : length` lines ('#' starts a comment). @throws std::runtime_error "PATH:LINE: ...".
std::map<std::string, double> ReadTsplibOptima(const std::string& path);

/// The same from a stream; `source` names it in error messages.
std::map<std::string, double> ParseTsplibOptima(std::istream& in, const std::string& source);

}  // namespace asip
