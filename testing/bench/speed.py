#!/usr/bin/env python3
"""Speed and scale, side by side in one run: IsoTet's refinement alone against CGAL's
make_mesh_3 refinement alone, and (--full) both full pipelines, on the repository's
models at several sizes. Prints one markdown table: seconds, peak MB, tets, tets per
second, IsoTet's batches and where its refinement time goes (update, bad elements,
independent set, insertion; optimization and perturbation for the full pipeline), the
ratio to CGAL, and the fitted exponent of seconds against tets per mesher.

  python3 testing/bench/speed.py [--sizes "0.05 0.02 0.01"] [--threads N] [--full]
      [--baseline OLD/isotet-mesh] [--build-dir DIR] [--timeout S] [MODEL.off ...]

Sizes are fractions of each model's bounding-box diagonal (approximation: 0.002 of it,
radius-edge 2, feature angle 60, as README's benchmark). CGAL's sizes match radii
("CGAL r" in README: facet_size = L/sqrt(3), cell_size = L*sqrt(6)/4), which gives
vertex counts near IsoTet's. --baseline times a second isotet-mesh (an older build)
on the same runs, for the speed-up of a change.
"""
import argparse, math, os, re, subprocess, sys, tempfile

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def diagonal(path):
    with open(path) as f:
        words = [w for line in f for w in line.split('#')[0].split()]
    assert words[0] == 'OFF', path
    n = int(words[1])
    xyz = [float(w) for w in words[4:4 + 3 * n]]
    lo = [min(xyz[k::3]) for k in range(3)]
    hi = [max(xyz[k::3]) for k in range(3)]
    return math.sqrt(sum((h - l) ** 2 for l, h in zip(lo, hi)))


def timed(cmd, timeout):
    """Runs cmd under /usr/bin/time; returns (wall seconds, peak MB, output) or None."""
    with tempfile.NamedTemporaryFile('r', suffix='.time') as t:
        try:
            p = subprocess.run(['/usr/bin/time', '-f', '%e %M', '-o', t.name] + cmd, capture_output=True,
                               text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return None
        if p.returncode != 0:
            sys.stderr.write('failed: %s\n%s\n' % (' '.join(cmd), p.stderr[-2000:]))
            return None
        wall, kb = t.read().split()[-2:]
        return float(wall), int(kb) / 1024.0, p.stdout + p.stderr


def field(text, pattern, cast=float):
    m = re.search(pattern, text)
    return cast(m.group(1)) if m else None


def isotet_run(binary, surface, L, E, full, threads, timeout, out):
    cmd = [binary, surface, '-o', out, '--size', repr(L), '--approx', repr(E), '--facet-ratio', '2',
           '--tet-ratio', '2', '--feature-angle', '60']
    if threads is not None:  # an older build may not know the option
        cmd += ['--threads', str(threads)]
    if not full:
        cmd += ['--optimizer', 'none', '--no-perturb']
    r = timed(cmd, timeout)
    if r is None:
        return None
    wall, mb, text = r
    row = {'seconds': wall, 'mb': mb, 'tets': field(text, r'tets (\d+)', int),
           'vertices': field(text, r'vertices (\d+)', int), 'min': field(text, r'min dihedral ([\d.]+)'),
           'rounds': field(text, r'profile: rounds (\d+)', int)}
    for key, pattern in [('update', r'update ([\d.]+)'), ('bad', r'bad elements ([\d.]+)'),
                         ('set', r'independent set ([\d.]+)'), ('insert', r'insertion ([\d.]+)'),
                         ('opt', r'profile: .*optimization ([\d.]+)'), ('perturb', r'profile: .*perturbation ([\d.]+)')]:
        row[key] = field(text, pattern)
    return row


def cgal_run(binary, surface, L, E, full, timeout, out):
    cmd = [binary, surface, out, '--size', repr(L), '--approx', repr(E), '--ratio', '2', '--feature-angle', '60',
           '--matched-radii', '--stages', 'full' if full else 'refine']
    r = timed(cmd, timeout)
    if r is None:
        return None
    wall, mb, text = r
    tets = field(text, r'tets[ =:]+(\d+)', int)
    vertices = field(text, r'vertices[ =:]+(\d+)', int)
    if tets is None:  # count from the MEDIT file
        with open(out) as f:
            lines = f.read().split('\n')
        for i, line in enumerate(lines):
            if line.strip() == 'Tetrahedra':
                tets = int(lines[i + 1])
            if line.strip() == 'Vertices':
                vertices = int(lines[i + 1])
    return {'seconds': wall, 'mb': mb, 'tets': tets, 'vertices': vertices}


def exponent(rows):
    pts = [(math.log(r['tets']), math.log(r['seconds'])) for r in rows if r and r['tets'] and r['seconds'] > 0]
    if len(pts) < 2:
        return None
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    return sum((x - mx) * (y - my) for x, y in pts) / sxx if sxx > 0 else None


def fmt(v, spec='%.2f'):
    return '-' if v is None else spec % v


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('models', nargs='*')
    ap.add_argument('--sizes', default='0.05 0.02 0.01')
    ap.add_argument('--threads', type=int, default=0)
    ap.add_argument('--full', action='store_true')
    ap.add_argument('--baseline')
    ap.add_argument('--build-dir', default=os.path.join(root, 'build'))
    ap.add_argument('--timeout', type=float, default=1800)
    a = ap.parse_args()
    models = a.models or [os.path.join(root, 'testing', 'data', m + '.off') for m in ('fandisk', 'elephant', 'part')]
    isotet = os.path.join(a.build_dir, 'bin', 'isotet-mesh')
    cgal = os.path.join(a.build_dir, 'bin', 'isotet-cgal-mesh')
    work = tempfile.mkdtemp(prefix='isotet-speed-')
    print('threads %s; sizes %s of the diagonal; approximation 0.002 of it; %s\n' %
          (a.threads or 'all cores', a.sizes, 'full pipelines' if a.full else 'refinement alone'))
    head = ('| model | size | mesher | vertices | tets | seconds | peak MB | tets/s | batches | update | bad elements '
            '| independent set | insertion | optimization | perturbation | seconds / CGAL |')
    print(head)
    print('|' + '---|' * (head.count('|') - 1))
    series = {}
    for surface in models:
        name = os.path.splitext(os.path.basename(surface))[0]
        d = diagonal(surface)
        for s in a.sizes.split():
            L, E = float(s) * d, 0.002 * d
            runs = []
            c = cgal_run(cgal, surface, L, E, a.full, a.timeout, os.path.join(work, 'c.mesh'))
            i = isotet_run(isotet, surface, L, E, a.full, a.threads, a.timeout, os.path.join(work, 'i.vtu'))
            runs.append(('IsoTet', i))
            if a.baseline:
                runs.append(('IsoTet baseline', isotet_run(a.baseline, surface, L, E, a.full, None, a.timeout,
                                                           os.path.join(work, 'b.vtu'))))
            runs.append(('CGAL r', c))
            for label, r in runs:
                series.setdefault((name, label), []).append(r)
                if r is None:
                    print('| %s | %s | %s | failed or over %g s |' % (name, s, label, a.timeout))
                    continue
                ratio = r['seconds'] / c['seconds'] if c and c['seconds'] > 0 else None
                print('| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |' % (
                    name, s, label, fmt(r.get('vertices'), '%d'), fmt(r.get('tets'), '%d'), fmt(r['seconds']),
                    fmt(r['mb'], '%.0f'), fmt(r['tets'] / r['seconds'] if r.get('tets') and r['seconds'] > 0 else None,
                                             '%.0f'), fmt(r.get('rounds'), '%d'), fmt(r.get('update')),
                    fmt(r.get('bad')), fmt(r.get('set')), fmt(r.get('insert')), fmt(r.get('opt')),
                    fmt(r.get('perturb')), fmt(ratio)))
                sys.stdout.flush()
    print('\nfitted exponent of seconds against tets:')
    for (name, label), rows in series.items():
        e = exponent(rows)
        print('  %s %s: %s' % (name, label, fmt(e)))


if __name__ == '__main__':
    main()
