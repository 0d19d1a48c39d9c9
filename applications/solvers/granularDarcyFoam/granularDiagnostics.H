// Diagnostics at write times: share of the granular region where plain
// mu(I) is ill-posed, extreme viscosities
if (runTime.writeTime())
{
    Info<< "Granular rheology: ill-posed share of the granular region "
        << rheology->illPosedFraction(inertialNumber, alpha1)
        << ", eta min " << min(eta).value() << " max " << max(eta).value()
        << " Pa s" << endl;
}
