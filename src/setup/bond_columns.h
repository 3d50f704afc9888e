// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The per-bond coefficients of a bond list (docs/exchange.md, "Per-bond
// coefficients"): force-unit columns that map one to one onto the fields of
// each model's Coeffs, so that a list written by `debond export` puts back
// the same coefficients bit for bit, and a list from another code sets each
// bond's stiffness and strength in newtons without a per-area conversion.
#pragma once

#include <cstdint>
#include <string_view>

#include "specimen/specimen_csv.h"
#include "world/install.h"

namespace debond {

/// Whether a coefficient column applies to the bond model named `model`
/// (never, for a model that has no columns: its bonds take the rule's values).
bool bondColumnApplies(std::string_view model, BondColumn column);

/// Bond particles i and j (indices, i < j) with the rule's model, as
/// installBond does, then replace the coefficients the row gives. A column
/// that does not apply to the rule's model must have been refused before.
void installBondWithColumns(World& w, std::uint32_t i, std::uint32_t j, const BondRule& rule,
                            const CsvBond& row);

/// A bond's coefficients as the row's columns (those of its model; the
/// others unset).
void setBondColumns(const ContactBond::Coeffs& c, CsvBond& row);
void setBondColumns(const ParallelBond::Coeffs& c, CsvBond& row);
void setBondColumns(const SofteningBond::Coeffs& c, CsvBond& row);
/// A model without per-bond columns leaves them all unset.
template <class Coeffs>
void setBondColumns(const Coeffs&, CsvBond&) {}

}  // namespace debond
