# nbgrader's exchange for zero-to-jupyterhub (deploy/z2jh-values.yaml mounts it): apply it in
# the hub's namespace (kubectl apply -n <namespace> -f deploy/z2jh-exchange-pvc.yaml), then
# make its root mode 1777 once (from any pod that mounts it). NOT run by the course's tests.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: nbgrader-exchange
spec:
  accessModes: [ReadWriteMany]
  storageClassName: <a storage class that supports ReadWriteMany>
  resources:
    requests:
      storage: 10Gi
