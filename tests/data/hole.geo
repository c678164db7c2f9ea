SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1, 1};
Disk(2) = {0.5, 0.5, 0, 0.2};
BooleanDifference(3) = {Surface{1}; Delete;}{Surface{2}; Delete;};
Mesh.CharacteristicLengthMax = 0.05;
Physical Surface(1) = {3};
Physical Curve(5) = {5};
Physical Curve(1) = {1, 2, 3, 4};
