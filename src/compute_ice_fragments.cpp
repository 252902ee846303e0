/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   compute ID group ice/fragments [bins N] [rho RHO] [vunit V0]

   The fragments of the ice of the group, from the intact bonds only
   (IceLattice::FragmentLabels, as compute ice/fragment/atom). Global vector:
   [1] fragments of at least 2 nodes, [2] nodes in the largest fragment,
   [3] mean nodes per fragment weighted by fragment size (sum n^2 / sum n over
   every fragment, single nodes included: the size of the fragment a node
   picked at random belongs to), [4] single nodes (no intact bond in the
   group), [5] volume of the largest fragment. Global array, N rows (row k+1
   for k = 0 .. N-1): [1] 2^k, [2] fragments of 2^k .. 2^(k+1)-1 nodes,
   [3] nodes in them, [4] V0 2^k, [5] fragments of volume V0 2^k .. V0 2^(k+1),
   [6] volume in them; the last row takes every larger fragment. The volume
   of a node is its mass / rho: the volume of ice h A of its cell in 2-D (the
   material sets give a node the mass rho h A), its volume in 3-D.
------------------------------------------------------------------------- */

#include "compute_ice_fragments.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "group.h"
#include "ice_args.h"
#include "memory.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <vector>

using namespace LAMMPS_NS;

static constexpr const char *USAGE = "compute ID group ice/fragments [bins N] [rho RHO] [vunit V0]";
static constexpr int BINS_DEFAULT = 24;

ComputeIceFragments::ComputeIceFragments(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), labels(lmp, this), nbins(BINS_DEFAULT), rho(1.0), vunit(0.0), computed(-1)
{
  const IceLattice::ArgParser args(lmp, "Compute ice/fragments");
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg)
      error->all(FLERR, "Compute ice/fragments: keyword {} needs a value (expected '{}')", arg[iarg], USAGE);
    if (strcmp(arg[iarg], "bins") == 0) {
      const double b = args.number("bins", arg[iarg + 1], IceLattice::ArgParser::POSITIVE);
      if (b != std::floor(b) || b > 62)
        error->all(FLERR, "Compute ice/fragments: bins must be a whole number from 1 to 62, got {}", arg[iarg + 1]);
      nbins = (int) b;
    } else if (strcmp(arg[iarg], "rho") == 0) {
      rho = args.number("rho (density)", arg[iarg + 1], IceLattice::ArgParser::POSITIVE);
    } else if (strcmp(arg[iarg], "vunit") == 0) {
      vunit = args.number("vunit (volume of the first bin)", arg[iarg + 1], IceLattice::ArgParser::POSITIVE);
    } else {
      error->all(FLERR, "Compute ice/fragments: unknown keyword '{}' (expected '{}')", arg[iarg], USAGE);
    }
  }
  if (atom->molecular != 1)
    error->all(FLERR, "Compute ice/fragments requires an atom style with bonds (e.g. atom_style bond)");
  if (atom->tag_enable == 0) error->all(FLERR, "Compute ice/fragments requires atom IDs");

  vector_flag = 1;
  size_vector = NVECTOR;
  extvector = 0;
  array_flag = 1;
  size_array_rows = nbins;
  size_array_cols = NCOLUMNS;
  extarray = 0;
  comm_forward = comm_reverse = IceLattice::FragmentLabels::COMM_SIZE;
  vector = new double[NVECTOR];
  memory->create(array, nbins, NCOLUMNS, "ice/fragments:array");
}

ComputeIceFragments::~ComputeIceFragments()
{
  delete[] vector;
  memory->destroy(array);
}

void ComputeIceFragments::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (computed != update->ntimestep) evaluate();
}

void ComputeIceFragments::compute_array()
{
  invoked_array = update->ntimestep;
  if (computed != update->ntimestep) evaluate();
}

// the bin of a size s >= 1 (in units of the first bin): floor(log2 s), the last bin open
static int bin_of(double s, int nbins)
{
  // a fragment of exactly 2^k units lands in bin k despite the rounding of its sum
  const int k = (s >= 1.0) ? (int) std::floor(std::log2(s * (1.0 + 1e-12))) : 0;
  return std::min(k, nbins - 1);
}

void ComputeIceFragments::evaluate()
{
  computed = update->ntimestep;
  labels.label(groupbit, group->dynamic[igroup] != 0);
  const double *id = labels.ids();
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type;
  auto volume = [&](int i) { return (rmass ? rmass[i] : mass[type[i]]) / rho; };

  // the unit of the volume bins
  double v0 = vunit;
  if (!(v0 > 0.0)) {
    double mine = HUGE_VAL;
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) mine = std::min(mine, volume(i));
    MPI_Allreduce(&mine, &v0, 1, MPI_DOUBLE, MPI_MIN, world);
    if (!(v0 < HUGE_VAL) || !(v0 > 0.0)) v0 = 1.0;    // an empty group (or massless nodes)
  }

  // single nodes, binned here; the pieces of the larger fragments on this rank
  // [0] single nodes, [1] the largest of their volumes (a maximum), then by volume bin
  // their count and their volume
  std::vector<double> sums(2 + 2 * nbins, 0.0);
  // the pieces of the larger fragments on this rank, per union-find set (its root)
  const int nall = nlocal + atom->nghost;
  if ((int) set_nodes.size() < nall) {
    set_nodes.resize(nall);
    set_volume.resize(nall);
  }
  std::fill(set_nodes.begin(), set_nodes.begin() + nall, 0.0);
  std::fill(set_volume.begin(), set_volume.begin() + nall, 0.0);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double v = volume(i);
    if (labels.degree(i) == 0) {
      const int k = bin_of(v / v0, nbins);
      sums[0] += 1.0;
      sums[1] = std::max(sums[1], v);
      sums[2 + k] += 1.0;
      sums[2 + nbins + k] += v;
    } else {
      const int r = labels.set_of(i);
      set_nodes[r] += 1.0;
      set_volume[r] += v;
    }
  }
  std::vector<double> allsums(sums.size());
  MPI_Allreduce(sums.data(), allsums.data(), (int) sums.size(), MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&sums[1], &allsums[1], 1, MPI_DOUBLE, MPI_MAX, world);

  // every rank gathers the pieces (ID, nodes, volume) of every rank and adds them up
  std::vector<double> mine;
  for (int r = 0; r < nall; r++)
    if (set_nodes[r] > 0.0) {
      mine.push_back(id[r]);
      mine.push_back(set_nodes[r]);
      mine.push_back(set_volume[r]);
    }
  int nmine = (int) mine.size();
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> all(displs.back() + counts.back());
  MPI_Allgatherv(mine.data(), nmine, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, world);
  // summed in the order of the fragment IDs: the same sums on every rank
  std::vector<std::pair<double, std::pair<double, double>>> frags;
  {
    std::unordered_map<double, std::pair<double, double>> merged;
    for (size_t k = 0; k < all.size(); k += 3) {
      auto &p = merged[all[k]];
      p.first += all[k + 1];
      p.second += all[k + 2];
    }
    frags.assign(merged.begin(), merged.end());
    std::sort(frags.begin(), frags.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
  }

  for (int k = 0; k < nbins; k++) {
    array[k][EDGE_NODES] = std::ldexp(1.0, k);
    array[k][EDGE_VOLUME] = v0 * std::ldexp(1.0, k);
    array[k][COUNT_NODES] = array[k][NODES] = array[k][COUNT_VOLUME] = array[k][VOLUME] = 0.0;
  }
  const double nsingle = allsums[0];
  array[0][COUNT_NODES] = nsingle;
  array[0][NODES] = nsingle;
  for (int k = 0; k < nbins; k++) {
    array[k][COUNT_VOLUME] = allsums[2 + k];
    array[k][VOLUME] = allsums[2 + nbins + k];
  }
  double largest = nsingle > 0.0 ? 1.0 : 0.0, largest_volume = allsums[1];
  double sum_n = nsingle, sum_n2 = nsingle;
  double nfrag = 0.0;
  for (const auto &f : frags) {
    const double n = f.second.first, v = f.second.second;
    nfrag += 1.0;
    sum_n += n;
    sum_n2 += n * n;
    if (n > largest || (n == largest && v > largest_volume)) {
      largest = n;
      largest_volume = v;
    }
    const int kn = bin_of(n, nbins), kv = bin_of(v / v0, nbins);
    array[kn][COUNT_NODES] += 1.0;
    array[kn][NODES] += n;
    array[kv][COUNT_VOLUME] += 1.0;
    array[kv][VOLUME] += v;
  }
  vector[NFRAG] = nfrag;
  vector[LARGEST] = largest;
  vector[MEAN_WEIGHTED] = (sum_n > 0.0) ? sum_n2 / sum_n : 0.0;
  vector[NSINGLE] = nsingle;
  vector[LARGEST_VOLUME] = largest_volume;
}

int ComputeIceFragments::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  return labels.pack_forward_comm(n, list, buf);
}

void ComputeIceFragments::unpack_forward_comm(int n, int first, double *buf)
{
  labels.unpack_forward_comm(n, first, buf);
}

int ComputeIceFragments::pack_reverse_comm(int n, int first, double *buf)
{
  return labels.pack_reverse_comm(n, first, buf);
}

void ComputeIceFragments::unpack_reverse_comm(int n, int *list, double *buf)
{
  labels.unpack_reverse_comm(n, list, buf);
}

double ComputeIceFragments::memory_usage()
{
  return labels.memory_usage() + (double) nbins * NCOLUMNS * sizeof(double);
}
