% Peer timings for benchmarks/frequency_response_benchmark.cpp (run by it when octave is installed):
% the same work done the way an Octave user would, hand-vectorised, timed by cputime (CPU seconds
% of the process, like the C++ rows' thread CPU time; the benchmark runs Octave with one BLAS
% thread) after a warm-up. Prints "name microseconds" lines.
%   octave --no-gui --quiet peer_timings.m MIMO_FILE
% MIMO_FILE holds A (24x24), B (24x12), C (12x24), D (12x12) as written by the benchmark (ASCII, one
% matrix after the other, rows of numbers, with a header line "rows cols" before each).
pkg load control
args = argv();
mimo_file = args{1};

function m = read_matrix(fid)
  dims = fscanf(fid, '%d', 2);
  m = fscanf(fid, '%lf', [dims(2), dims(1)])';
end

% --- One full chapter-8 analysis per point (small gain, passivity, spreads, poles) on a 600-point grid,
% polynomials evaluated with polyval on the whole grid at once (descending powers, as Octave wants).
function t_us = chapter8(points)
  ks = 10; wn = 30; zn = 0.7071; mr = 10; zv = 0.7071; wb = 10;
  w = logspace(-2, 4, 600); s = 1i * w;
  da = [1, 2 * zn * wn, wn^2]; ng = [2 * zn * wn, wn^2]; nz = [-ks, 0, 0];
  t0 = cputime();
  for wv = points
    kv = mr * wv^2; bv = 2 * zv * wv * mr;
    vm = [bv, kv]; robot = [mr, 0, 0];
    desired = robot + [0, vm];
    actual = conv(robot, da) + [0, 0, conv(ng, vm)] - [0, 0, nz];
    A = polyval(da, s); G = polyval(ng, s) ./ A; Z = polyval(nz, s) ./ A; V = polyval(vm, s);
    T = -V ./ polyval(desired, s); E = (1 - G) + Z ./ V;
    margin = 1 / max(abs(T .* E));
    CLa = A ./ polyval(actual, s); CL = 1 ./ polyval(desired, s);
    Y = s .* CLa; min_eig = min(2 * real(Y));
    band = w <= wb; Va = G .* V - Z;
    d_vm = max(abs(abs(V(band)) - abs(Va(band)))); d_cl = max(abs(abs(CL(band)) - abs(CLa(band))));
    p_cl = roots(desired); p_act = roots(actual); z_act = roots(da);
  end
  t_us = (cputime() - t0) / numel(points) * 1e6;
end

points = linspace(1, 60, 200);
chapter8(points(1:10));  % warm-up
printf('chapter8_point %.6g\n', chapter8(points));

% --- SISO CL' frequency response, 10^4 frequencies, as a transfer function.
ks = 10; wn = 30; zn = 0.7071; mr = 10; zv = 0.7071; wv = 5;
kv = mr * wv^2; bv = 2 * zv * wv * mr;
da = [1, 2 * zn * wn, wn^2]; ng = [2 * zn * wn, wn^2]; nz = [-ks, 0, 0];
actual = conv([mr, 0, 0], da) + [0, 0, conv(ng, [bv, kv])] - [0, 0, nz];
cl = tf(da, actual);
w = logspace(-2, 4, 10000);
h = freqresp(cl, w(1:100));
t0 = cputime(); for k = 1:20, h = freqresp(cl, w); end; printf('siso_freqresp %.6g\n', (cputime() - t0) / 20 * 1e6);

% --- 12x12 MIMO, 24 states: freqresp and sigma (all singular values) on the same grid.
fid = fopen(mimo_file, 'r');
A = read_matrix(fid); B = read_matrix(fid); C = read_matrix(fid); D = read_matrix(fid);
fclose(fid);
sys = ss(A, B, C, D);
h = freqresp(sys, w(1:100));
t0 = cputime(); for k = 1:3, h = freqresp(sys, w); end; printf('mimo_freqresp %.6g\n', (cputime() - t0) / 3 * 1e6);
sv = sigma(sys, w(1:100));  % with an output: no plot
t0 = cputime(); for k = 1:3, sv = sigma(sys, w); end; printf('mimo_sigma %.6g\n', (cputime() - t0) / 3 * 1e6);
