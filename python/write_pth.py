"""Writes ballast.pth, naming the build's python/ folder, into this interpreter's site-packages.

Run by the build (python/CMakeLists.txt) with each interpreter that should `import ballast`:
    python3 write_pth.py BUILD/python MAJOR.MINOR
An interpreter of another version than the module's is left alone (the extension would not load).
The .pth goes into the first site-packages folder that can be written (for root and Debian's python3:
/usr/local/lib/python3.X/dist-packages, the place for local additions), else the user's own.
"""
import os
import site
import sys

folder, version = sys.argv[1], sys.argv[2]
here = "%d.%d" % sys.version_info[:2]
if here != version:
    print("ballast.pth: %s is Python %s, the module is built for %s: not pointed at it" % (sys.executable, here, version))
    sys.exit(0)

candidates = list(site.getsitepackages()) if hasattr(site, "getsitepackages") else []
if site.ENABLE_USER_SITE:
    candidates.append(site.getusersitepackages())
for target in candidates:
    try:
        os.makedirs(target, exist_ok=True)
        path = os.path.join(target, "ballast.pth")
        text = folder + "\n"
        try:
            with open(path) as f:
                if f.read() == text:
                    sys.exit(0)  # already there: nothing to say
        except OSError:
            pass
        with open(path, "w") as f:
            f.write(text)
        print("ballast.pth: %s imports ballast from %s (%s)" % (sys.executable, folder, path))
        sys.exit(0)
    except OSError:
        continue
print("ballast.pth: no writable site-packages for %s; use PYTHONPATH=%s" % (sys.executable, folder))
