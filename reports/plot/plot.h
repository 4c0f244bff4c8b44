// SPDX-License-Identifier: MIT
// gs::plot, the report's plotting module on cairo: include this one header.
//   figure.h      Figure / Panel / series structs, validate()
//   ticks.h       nice 1-2-5 ticks and limits
//   render.h      PNG / SVG / PDF output, in-memory raster, layout (data-to-page mapping)
//   csv_export.h  the CSV of what a figure plots
#pragma once

#include "reports/plot/csv_export.h"
#include "reports/plot/figure.h"
#include "reports/plot/render.h"
#include "reports/plot/ticks.h"
