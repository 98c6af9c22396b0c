"""The README's example: the tracer used from Python alone, no scene file."""
import numpy as np


def test_readme_example_renders(tmp_path):
    from tracer import Camera, Checker, Finish, PointLight, Scene, Solid, Texture, Transform, render
    from tracer.csg import Difference
    from tracer.image import read_image, write_image
    from tracer.shapes import Box, Plane, Sphere

    scene = Scene(camera=Camera.look_at(location=(3, 2, -4), look_at=(0, 0, 0), angle=45))
    scene.add(Plane((0, 1, 0), -1, texture=Texture(Checker((1, 1, 1), (0.2, 0.2, 0.2)))))
    scene.add(Difference([Box((-1, -1, -1), (1, 1, 1)), Sphere((0, 0, 0), 1.3)],
                         texture=Texture(Solid((1, 0.4, 0.2)), Finish(phong=0.6)))
              .transformed(Transform.rotate((0, 30, 0))))
    scene.lights.append(PointLight((5, 8, -6), (1, 1, 1)))
    image, stats = render(scene, 80, 60)
    assert image.shape == (60, 80, 3) and np.isfinite(image).all()
    # what the difference leaves of the box is orange; through its middle the floor shows (grey)
    orange = (image[..., 0] > 1.5 * image[..., 2] + 0.05).sum()
    assert orange > 300
    centre = image[30, 40]
    assert np.allclose(centre[0], centre[2]) and stats["rays"] > 80 * 60
    write_image(tmp_path / "python.png", image)
    assert read_image(tmp_path / "python.png").shape == (60, 80, 3)
