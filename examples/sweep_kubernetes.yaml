# A sweep spread over a Kubernetes indexed Job: pod I of N runs the I-th contiguous block of the grid
# (`railfmu sweep --shard I/N` writes /data/out/sweep-I-of-N.csv, shard 0 with the header) on a shared
# volume; the merge Job concatenates the shards in order into sweep.csv, which equals the unsharded
# sweep's CSV (apart from the wall_time_s column). A pod whose runs partly fail exits non-zero, so the
# Job reports it failed (backoffLimitPerIndex: 0, no retry); its CSV still holds the rows.
#
#   kubectl apply -f examples/sweep_kubernetes.yaml -l step=shards    # the 4 shards
#   kubectl wait --for=condition=complete job/railfmu-sweep --timeout=2h
#   kubectl apply -f examples/sweep_kubernetes.yaml -l step=merge     # after all shards succeeded
#
# The image must hold the `railfmu` binary (cargo install --path cli) and the sweep file at
# /data/sweep.toml on the volume `railfmu-data` (a ReadWriteMany PersistentVolumeClaim).
apiVersion: batch/v1
kind: Job
metadata:
  name: railfmu-sweep
  labels: {app: railfmu, step: shards}
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimitPerIndex: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: railfmu:latest
          env:
            - name: SHARDS
              value: "4"          # = completions
          command: ["sh", "-c"]
          args:
            - railfmu sweep /data/sweep.toml --out /data/out --shard "$JOB_COMPLETION_INDEX/$SHARDS"
          resources:
            requests: {cpu: "4"}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: railfmu-data}
---
apiVersion: batch/v1
kind: Job
metadata:
  name: railfmu-sweep-merge
  labels: {app: railfmu, step: merge}
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: railfmu:latest
          command: ["sh", "-c"]
          args:
            - N=4; test "$(ls /data/out/sweep-*-of-$N.csv | wc -l)" -eq "$N" &&
              for i in $(seq 0 $((N - 1))); do cat "/data/out/sweep-$i-of-$N.csv"; done > /data/out/sweep.csv
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: railfmu-data}
