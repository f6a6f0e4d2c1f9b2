"""`cmake --install` puts a module that imports and renders from its installed place."""
import os
import subprocess
import sys
import sysconfig

BUILD = os.environ["VKPHONG_BUILD_DIR"]
SOURCE = os.environ["VKPHONG_SOURCE_DIR"]


def test_cmake_install_gives_an_importable_module_in_dist_packages(tmp_path):
    subprocess.run(["cmake", "--install", BUILD, "--prefix", str(tmp_path)], check=True, capture_output=True)
    version = sysconfig.get_python_version()
    site = tmp_path / "lib" / f"python{version}" / "dist-packages"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    code = ("import vkphong; s = vkphong.load(%r); "
            "print(vkphong.__file__); print(vkphong.Renderer(8, 8).render(s)['color'].shape)"
            % os.path.join(SOURCE, "assets", "scenes", "robot_arm.json"))
    run = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    where, shape = run.stdout.splitlines()
    assert where.startswith(str(site) + os.sep)
    assert shape == "(8, 8, 4)"
